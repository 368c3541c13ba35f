#include "sensor/skin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mjr::sensor {
namespace {

constexpr int kDarkLuma = 32;      // below: no chroma to judge
constexpr int kClipped = 250;      // a channel at or above: clipped
constexpr double kJudged = 0.25;   // share of judged pixels below which the share is unknown

}  // namespace

std::optional<double> SkinShare(const cv::Mat& rgb, const cv::Rect& box, double centre,
                                const SkinChroma& chroma) {
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument("SkinShare: expected a CV_8UC3 RGB image, got type " +
                                std::to_string(rgb.type()));
  if (!(centre > 0 && centre <= 1))
    throw std::invalid_argument("SkinShare: centre must be in (0, 1], got " + std::to_string(centre));
  if (box.width <= 0 || box.height <= 0) return std::nullopt;
  const int w = std::max(1, static_cast<int>(std::lround(box.width * centre)));
  const int h = std::max(1, static_cast<int>(std::lround(box.height * centre)));
  const cv::Rect middle =
      cv::Rect(box.x + (box.width - w) / 2, box.y + (box.height - h) / 2, w, h) &
      cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (middle.area() <= 0) return std::nullopt;
  long judged = 0, skin = 0;
  for (int y = middle.y; y < middle.y + middle.height; ++y) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(y);
    for (int x = middle.x; x < middle.x + middle.width; ++x) {
      const cv::Vec3b p = row[x];
      if (std::max({p[0], p[1], p[2]}) >= kClipped) continue;
      // BT.601, as COLOR_RGB2YCrCb computes it (before its rounding to 8 bits).
      const double r = p[0], g = p[1], b = p[2];
      const double luma = 0.299 * r + 0.587 * g + 0.114 * b;
      if (luma < kDarkLuma) continue;
      ++judged;
      const double cr = 128 + 0.713 * (r - luma), cb = 128 + 0.564 * (b - luma);
      skin += cr >= chroma.cr_min && cr <= chroma.cr_max && cb >= chroma.cb_min &&
              cb <= chroma.cb_max;
    }
  }
  if (judged < kJudged * middle.area()) return std::nullopt;
  return static_cast<double>(skin) / static_cast<double>(judged);
}

bool SkinGate::AppliesTo(const std::string& cls) const {
  return enabled() && std::find(classes.begin(), classes.end(), cls) != classes.end();
}

bool SkinGate::Passes(const cv::Mat& rgb, const std::string& cls, const cv::Rect& box) const {
  if (!AppliesTo(cls)) return true;
  const std::optional<double> share = SkinShare(rgb, box, centre);
  return !share || *share >= min_share;
}

void SkinGate::Validate() const {
  if (!(min_share >= 0 && min_share <= 1))
    throw std::invalid_argument("skin_gate must be in [0, 1], got " + std::to_string(min_share));
  if (!(centre > 0 && centre <= 1))
    throw std::invalid_argument("skin_centre must be in (0, 1], got " + std::to_string(centre));
}

}  // namespace mjr::sensor
