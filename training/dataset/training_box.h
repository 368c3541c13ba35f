#pragma once
// The training box: a box of a class's fixed aspect ratio fitted around the tight visible
// box, the same way every time (dissertation 5.2.2: "the scale of the bounding box should
// be the same for every training example").

#include <optional>

#include "sim/labels.h"
#include "training/dataset/classes.h"

namespace mjr::training {

/// Fits a box of aspect aspect_w:aspect_h (exact in integers) around `tight` in an image of
/// image_w x image_h pixels:
///  1. size: kCover: the smallest k with aspect_w*k >= tight.w and aspect_h*k >= tight.h;
///     kKeepHeight: the smallest k with aspect_h*k >= tight.h; width aspect_w*k and height
///     aspect_h*k;
///  2. position: centred on the tight box, the extra split with the smaller half on the
///     left/top (floor; a narrower box is centred the same way);
///  3. shifted (not shrunk) to lie inside the image;
///  4. none if it is larger than the image.
/// With kCover the result always contains `tight`; with kKeepHeight it spans its height.
/// Preconditions: tight non-empty and inside the image, aspect parts >= 1.
std::optional<PixelBox> FitTrainingBox(const PixelBox& tight, int aspect_w, int aspect_h,
                                       int image_w, int image_h, BoxFit fit = BoxFit::kCover);

}  // namespace mjr::training
