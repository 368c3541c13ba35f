#include "training/dataset/rle.h"

#include <stdexcept>

namespace mjr::training {

std::vector<uint32_t> EncodeRle(const cv::Mat& mask) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("EncodeRle: mask must be CV_8UC1");
  std::vector<uint32_t> counts;
  uint8_t current = 0;
  uint32_t run = 0;
  for (int x = 0; x < mask.cols; ++x) {
    for (int y = 0; y < mask.rows; ++y) {
      const uint8_t v = mask.at<uint8_t>(y, x) ? 1 : 0;
      if (v != current) {
        counts.push_back(run);
        run = 0;
        current = v;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return counts;
}

cv::Mat DecodeRle(const std::vector<uint32_t>& counts, int height, int width) {
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8UC1);
  const long total = static_cast<long>(height) * width;
  long p = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    if (p + static_cast<long>(counts[i]) > total) {
      throw std::invalid_argument("RLE counts exceed the image size " + std::to_string(width) +
                                  "x" + std::to_string(height));
    }
    if (i % 2 == 1) {
      for (long q = p; q < p + static_cast<long>(counts[i]); ++q) {
        mask.at<uint8_t>(static_cast<int>(q % height), static_cast<int>(q / height)) = 1;
      }
    }
    p += counts[i];
  }
  if (p != total) {
    throw std::invalid_argument("RLE counts sum to " + std::to_string(p) + ", expected " +
                                std::to_string(total));
  }
  return mask;
}

std::string RleToString(const std::vector<uint32_t>& counts) {
  std::string s;
  for (size_t i = 0; i < counts.size(); ++i) {
    long x = static_cast<long>(counts[i]);
    if (i > 2) x -= static_cast<long>(counts[i - 2]);
    bool more = true;
    while (more) {
      char c = static_cast<char>(x & 0x1f);
      x >>= 5;  // arithmetic shift: negative deltas end at -1
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

std::vector<uint32_t> RleFromString(const std::string& s) {
  std::vector<uint32_t> counts;
  size_t p = 0;
  while (p < s.size()) {
    long x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= s.size()) throw std::invalid_argument("RLE string ends inside a count");
      const int c = static_cast<unsigned char>(s[p]) - 48;
      if (c < 0 || c > 63)
        throw std::invalid_argument("RLE string has a bad character '" + std::string(1, s[p]) +
                                    "'");
      x |= static_cast<long>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10)) x |= -1L << (5 * k);
    }
    if (counts.size() > 2) x += static_cast<long>(counts[counts.size() - 2]);
    if (x < 0) throw std::invalid_argument("RLE string decodes to a negative count");
    counts.push_back(static_cast<uint32_t>(x));
  }
  return counts;
}

long RleArea(const std::vector<uint32_t>& counts) {
  long a = 0;
  for (size_t i = 1; i < counts.size(); i += 2) a += counts[i];
  return a;
}

}  // namespace mjr::training
