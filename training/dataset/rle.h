#pragma once
// Run-length encoded binary masks in COCO's format (pycocotools maskApi): counts of
// alternating runs of 0s and 1s, starting with 0s, over the pixels in column-major order
// (down each column, columns left to right); and COCO's compressed string form of the
// counts (6 bits per character, ASCII 48..111, each count after the second stored as the
// difference to the count two before).

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace mjr::training {

/// Run lengths of a CV_8UC1 mask (non-zero = 1), column-major, first run of zeros (may be 0).
std::vector<uint32_t> EncodeRle(const cv::Mat& mask);

/// The mask (CV_8UC1 of 0/1) of `counts` for a height x width image. Throws
/// std::invalid_argument if the counts do not sum to height*width.
cv::Mat DecodeRle(const std::vector<uint32_t>& counts, int height, int width);

/// COCO's compressed string of run lengths (pycocotools rleToString).
std::string RleToString(const std::vector<uint32_t>& counts);

/// Inverse of RleToString. Throws std::invalid_argument on a malformed string.
std::vector<uint32_t> RleFromString(const std::string& s);

/// Number of 1 pixels of `counts` (the sum of the odd-indexed runs).
long RleArea(const std::vector<uint32_t>& counts);

}  // namespace mjr::training
