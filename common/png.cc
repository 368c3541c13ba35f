#include "common/png.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <vector>

namespace mjr {
namespace {

std::string Encode(const std::string& extension, const cv::Mat& image,
                   const std::vector<int>& params) {
  std::vector<uchar> buf;
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(extension, image, buf, params);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) {
    throw std::runtime_error(extension + " encoding failed for a " + std::to_string(image.cols) +
                             "x" + std::to_string(image.rows) + " image with " +
                             std::to_string(image.channels()) + " channel(s)");
  }
  return std::string(buf.begin(), buf.end());
}

}  // namespace

std::string EncodePng(const cv::Mat& image, int compression) {
  if (compression < 0) return Encode(".png", image, {});
  return Encode(".png", image, {cv::IMWRITE_PNG_COMPRESSION, compression});
}

std::string EncodeImage(const std::string& extension, const cv::Mat& image) {
  return Encode(extension, image, {});
}

}  // namespace mjr
