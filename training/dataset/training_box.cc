#include "training/dataset/training_box.h"

#include <algorithm>

#include "common/check.h"

namespace mjr::training {

std::optional<PixelBox> FitTrainingBox(const PixelBox& tight, int aspect_w, int aspect_h,
                                       int image_w, int image_h) {
  MJR_CHECK(aspect_w >= 1 && aspect_h >= 1);
  MJR_CHECK_MSG(!tight.empty() && tight.x >= 0 && tight.y >= 0 && tight.x + tight.w <= image_w &&
                    tight.y + tight.h <= image_h,
                "box " << tight.x << "," << tight.y << "," << tight.w << "," << tight.h);
  // Smallest integer scale that covers both sides.
  const int k = std::max((tight.w + aspect_w - 1) / aspect_w, (tight.h + aspect_h - 1) / aspect_h);
  PixelBox b;
  b.w = aspect_w * k;
  b.h = aspect_h * k;
  if (b.w > image_w || b.h > image_h) return std::nullopt;
  // Centre, then shift inside the image.
  b.x = tight.x - (b.w - tight.w) / 2;
  b.y = tight.y - (b.h - tight.h) / 2;
  b.x = std::clamp(b.x, 0, image_w - b.w);
  b.y = std::clamp(b.y, 0, image_h - b.h);
  return b;
}

}  // namespace mjr::training
