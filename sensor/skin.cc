#include "sensor/skin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mjr::sensor {
namespace {

constexpr int kDarkLuma = 32;      // below: no chroma to judge
constexpr int kClipped = 250;      // a channel at or above: clipped
constexpr double kJudged = 0.25;   // share of judged pixels below which the share is unknown

enum class Pixel { kSkin, kOther, kUnjudged };

Pixel Classify(const cv::Vec3b& p, const SkinChroma& chroma) {
  if (std::max({p[0], p[1], p[2]}) >= kClipped) return Pixel::kUnjudged;
  // BT.601, as COLOR_RGB2YCrCb computes it (before its rounding to 8 bits).
  const double r = p[0], g = p[1], b = p[2];
  const double luma = 0.299 * r + 0.587 * g + 0.114 * b;
  if (luma < kDarkLuma) return Pixel::kUnjudged;
  const double cr = 128 + 0.713 * (r - luma), cb = 128 + 0.564 * (b - luma);
  return cr >= chroma.cr_min && cr <= chroma.cr_max && cb >= chroma.cb_min && cb <= chroma.cb_max
             ? Pixel::kSkin
             : Pixel::kOther;
}

void RequireRgb(const cv::Mat& rgb, const char* what) {
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument(std::string(what) + ": expected a CV_8UC3 RGB image, got type " +
                                std::to_string(rgb.type()));
}

}  // namespace

cv::Mat SkinCandidates(const cv::Mat& rgb, const SkinChroma& chroma) {
  RequireRgb(rgb, "SkinCandidates");
  cv::Mat out(rgb.size(), CV_8UC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const cv::Vec3b* in = rgb.ptr<cv::Vec3b>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x) o[x] = Classify(in[x], chroma) != Pixel::kOther;
  }
  return out;
}

std::optional<double> SkinShare(const cv::Mat& rgb, const cv::Rect& box, double centre,
                                const SkinChroma& chroma) {
  RequireRgb(rgb, "SkinShare");
  if (!(centre > 0 && centre <= 1))
    throw std::invalid_argument("SkinShare: centre must be in (0, 1], got " + std::to_string(centre));
  if (box.width <= 0 || box.height <= 0) return std::nullopt;
  const cv::Rect middle = internal::CentralPart(box, centre) & cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (middle.area() <= 0) return std::nullopt;
  long judged = 0, skin = 0;
  for (int y = middle.y; y < middle.y + middle.height; ++y) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(y);
    for (int x = middle.x; x < middle.x + middle.width; ++x) {
      const Pixel c = Classify(row[x], chroma);
      judged += c != Pixel::kUnjudged;
      skin += c == Pixel::kSkin;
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

WindowMask SkinGate::Prefilter(const cv::Mat& rgb) const {
  return WindowMask::Of(SkinCandidates(rgb), centre, min_share / 2);
}

void SkinGate::Validate() const {
  if (!(min_share >= 0 && min_share <= 1))
    throw std::invalid_argument("skin_gate must be in [0, 1], got " + std::to_string(min_share));
  if (!(centre > 0 && centre <= 1))
    throw std::invalid_argument("skin_centre must be in (0, 1], got " + std::to_string(centre));
}

}  // namespace mjr::sensor
