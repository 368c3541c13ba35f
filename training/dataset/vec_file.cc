#include "training/dataset/vec_file.h"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/file_io.h"

namespace mjr::training {
namespace {

void PutLe(std::string* s, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
uint32_t GetLe(const std::string& s, size_t at, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= static_cast<uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

}  // namespace

std::string EncodeVec(const std::vector<cv::Mat>& samples, int w, int h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("EncodeVec: bad sample size");
  const int vecsize = w * h;
  std::string s;
  s.reserve(12 + samples.size() * (1 + 2 * vecsize));
  PutLe(&s, static_cast<uint32_t>(samples.size()), 4);
  PutLe(&s, static_cast<uint32_t>(vecsize), 4);
  PutLe(&s, 0, 2);
  PutLe(&s, 0, 2);
  for (const cv::Mat& m : samples) {
    if (m.type() != CV_8UC1 || m.cols != w || m.rows != h) {
      throw std::invalid_argument("EncodeVec: sample is not " + std::to_string(w) + "x" +
                                  std::to_string(h) + " CV_8UC1");
    }
    s.push_back(0);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) PutLe(&s, m.at<uint8_t>(y, x), 2);
    }
  }
  return s;
}

std::vector<cv::Mat> DecodeVec(const std::string& bytes, int w, int h, const std::string& name) {
  if (bytes.size() < 12)
    throw std::runtime_error(name + ": .vec file shorter than its 12-byte header");
  const int32_t count = static_cast<int32_t>(GetLe(bytes, 0, 4));
  const int32_t vecsize = static_cast<int32_t>(GetLe(bytes, 4, 4));
  if (count < 0)
    throw std::runtime_error(name + ": negative sample count " + std::to_string(count));
  if (vecsize != w * h) {
    throw std::runtime_error(name + ": vecsize " + std::to_string(vecsize) + " does not match " +
                             std::to_string(w) + "x" + std::to_string(h));
  }
  if (GetLe(bytes, 8, 2) != 0 || GetLe(bytes, 10, 2) != 0) {
    throw std::runtime_error(name + ": header padding is not zero");
  }
  const size_t per = 1 + 2 * static_cast<size_t>(vecsize);
  if (bytes.size() != 12 + per * count) {
    throw std::runtime_error(name + ": size " + std::to_string(bytes.size()) + " bytes, expected " +
                             std::to_string(12 + per * count) + " for " + std::to_string(count) +
                             " samples");
  }
  std::vector<cv::Mat> out;
  for (int i = 0; i < count; ++i) {
    const size_t at = 12 + per * i + 1;
    cv::Mat m(h, w, CV_8UC1);
    for (int p = 0; p < vecsize; ++p) {
      const uint32_t v = GetLe(bytes, at + 2 * p, 2);
      if (v > 255)
        throw std::runtime_error(name + ": sample " + std::to_string(i) + " has value " +
                                 std::to_string(v) + " > 255");
      m.at<uint8_t>(p / w, p % w) = static_cast<uint8_t>(v);
    }
    out.push_back(m);
  }
  return out;
}

std::vector<cv::Mat> ReadVecFile(const std::filesystem::path& file, int w, int h) {
  return DecodeVec(ReadFileBytes(file), w, h, file.string());
}

}  // namespace mjr::training
