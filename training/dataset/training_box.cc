#include "training/dataset/training_box.h"

#include <algorithm>

#include "common/check.h"

namespace mjr::training {

std::optional<PixelBox> FitTrainingBox(const PixelBox& tight, int aspect_w, int aspect_h,
                                       int image_w, int image_h, BoxFit fit) {
  MJR_CHECK(aspect_w >= 1 && aspect_h >= 1);
  MJR_CHECK_MSG(!tight.empty() && tight.x >= 0 && tight.y >= 0 && tight.x + tight.w <= image_w &&
                    tight.y + tight.h <= image_h,
                "box " << tight.x << "," << tight.y << "," << tight.w << "," << tight.h);
  // Smallest integer scale that covers both sides (or the height alone).
  const int kh = (tight.h + aspect_h - 1) / aspect_h;
  const int k = fit == BoxFit::kKeepHeight ? kh : std::max((tight.w + aspect_w - 1) / aspect_w, kh);
  PixelBox b;
  b.w = aspect_w * k;
  b.h = aspect_h * k;
  if (b.w > image_w || b.h > image_h) return std::nullopt;
  // Centre (floor of half the difference, so a narrower box is centred as a wider one),
  // then shift inside the image.
  const auto half = [](int d) { return d >= 0 ? d / 2 : -((-d + 1) / 2); };
  b.x = tight.x - half(b.w - tight.w);
  b.y = tight.y - (b.h - tight.h) / 2;
  b.x = std::clamp(b.x, 0, image_w - b.w);
  b.y = std::clamp(b.y, 0, image_h - b.h);
  return b;
}

}  // namespace mjr::training
