#pragma once
// Image encoding that throws instead of returning false: the same pixels and level give
// the same bytes.

#include <opencv2/core.hpp>

#include <string>

namespace mjr {

/// PNG bytes of an 8-bit (1, 3 or 4 channel, BGR order) or 16-bit image. `compression`
/// 0..9 sets zlib's level; -1 keeps OpenCV's default. Throws std::runtime_error when
/// OpenCV cannot encode the image.
std::string EncodePng(const cv::Mat& image, int compression = -1);

/// Encodes in the format of `extension` (".png", ".jpg", ...) with OpenCV's defaults.
/// Throws std::runtime_error naming the extension when encoding fails.
std::string EncodeImage(const std::string& extension, const cv::Mat& image);

}  // namespace mjr
