#pragma once
// The feature pools a cascade is trained from, generated exactly as opencv_traincascade
// generates them (../shared/reference/cascade_format.md, "traincascade's templates"), so
// that a window size and mode give the same features in the same order.

#include <string>
#include <vector>

#include "sensor/cascade.h"

namespace mjr::training {

/// Haar feature sets: BASIC (upright edges, lines, diagonal), CORE (+ 4-wide lines and
/// centre-surround), ALL (+ 45° tilted edges and lines).
enum class HaarMode { kBasic, kCore, kAll };

/// "BASIC", "CORE", "ALL".
const char* HaarModeName(HaarMode mode);
/// Parses a mode name (case-sensitive, as opencv_traincascade's -mode). Throws
/// std::invalid_argument naming the value.
HaarMode ParseHaarMode(const std::string& name);

/// Every Haar feature of a width × height window in `mode`, in traincascade's order: for
/// each top-left (x, y) and cell size (dx, dy), the templates x2, y2, x3, y3, [x4, y4],
/// x2_y2, [centre-surround], [tilted x2, y2, x3, y3, x4, y4]. The whole rectangle has
/// weight −1 and the inner part a positive weight, so a flat patch gives 0.
std::vector<sensor::HaarFeature> GenerateHaarFeatures(int width, int height, HaarMode mode);

/// Every LBP feature of a window: 3×3 grids of w × h blocks (w, h >= 1) at every position
/// where the grid fits, in traincascade's order (x, y, then w, h).
std::vector<sensor::LbpFeature> GenerateLbpFeatures(int width, int height);

/// The pool a cascade of `type` is trained from, as a model without stages (type, window
/// size and features): the Haar features of `mode`, or the LBP features. `symmetric` (for
/// objects with vertical symmetry, the dissertation's option) keeps only the features whose
/// bounding box is centred in the left half of the window or on its axis: the right half
/// mirrors the left, so the pool is about halved and stages train faster.
sensor::CascadeModel GenerateFeaturePool(sensor::CascadeFeatureType type, int width, int height,
                                         HaarMode mode, bool symmetric);

}  // namespace mjr::training
