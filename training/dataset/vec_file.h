#pragma once
// opencv_createsamples' binary .vec file of size-normalised grey samples, as read by
// opencv_traincascade. Little-endian layout:
//   int32 count, int32 vecsize (= w*h), int16 0, int16 0,
//   then per sample: one byte 0, then vecsize int16 pixel values (row-major, 0..255).
// The file does not store w and h; the reader must be told them (their product is checked).

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace mjr::training {

/// The bytes of a .vec file holding `samples` (each CV_8UC1, all of size w x h).
/// Throws std::invalid_argument for mixed sizes or types.
std::string EncodeVec(const std::vector<cv::Mat>& samples, int w, int h);

/// Reads a .vec file of w x h samples. Throws std::runtime_error naming the file and the
/// problem (short file, vecsize != w*h, bad header).
std::vector<cv::Mat> ReadVecFile(const std::filesystem::path& file, int w, int h);

/// Parses .vec bytes; `name` is used in messages.
std::vector<cv::Mat> DecodeVec(const std::string& bytes, int w, int h, const std::string& name);

}  // namespace mjr::training
