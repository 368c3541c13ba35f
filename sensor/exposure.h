#pragma once
// Camera auto-exposure: the renderer's image stands for what a camera would record at unit
// gain; a robot camera meters the frame and sets its gain so that the scene's mean
// brightness reaches a target, within limits, and pays for gain with sensor noise.
//
// Model, per frame (stateless, so any frame can be rendered alone and the same seed gives
// the same bytes):
//   lin   = (v / 255)^gamma                  decode the rendered 8-bit value (per channel)
//   Y     = 0.2126 R + 0.7152 G + 0.0722 B   linear luminance
//   m     = Σ w(x, y) Y / Σ w(x, y)          metering: uniform ("average") or centre-weighted
//                                            (w = 1 + 3 exp(-r² / (2 · 0.3²)), r the
//                                            distance from the centre over the half-diagonal)
//   gain  = clamp(target^gamma / m, min_gain, max_gain)      (target is a display grey level)
//   out   = gain · lin + n,  n ~ Normal(0, sqrt(gain · out_clean / full_well + (gain · read_noise)²))
//   v'    = 255 · clamp(out, 0, 1)^(1/gamma)                 the response curve
// Shot noise grows as the square root of the gain and read noise linearly with it, so a
// dark scene brought up to the target carries visibly more noise than a bright one.
//
// YAML (a dataset's `exposure:`, a scenario camera's `exposure:`):
//   exposure: {auto: true, target: 0.45, metering: centre, min_gain: 0.25, max_gain: 16,
//              gamma: 2.2, full_well: 4000, read_noise: 0.0005}

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "common/random.h"

namespace YAML {
class Node;
}

namespace mjr {
class YamlReader;
}

namespace mjr::sensor {

/// Auto-exposure settings.
struct ExposureOptions {
  bool enabled = true;   ///< `auto`: false leaves the rendered image untouched
  double target = 0.45;  ///< wanted metered mean, display grey level in (0, 1)
  std::string metering = "centre";  ///< "centre" (centre-weighted) or "average"
  double min_gain = 0.25;           ///< lowest gain, > 0
  double max_gain = 16;             ///< highest gain, >= min_gain
  double gamma = 2.2;               ///< response curve exponent, in [1, 3]
  /// Signal (linear, full scale = 1) per photo-electron is 1 / full_well: shot noise.
  /// 0 disables noise altogether.
  double full_well = 4000;
  double read_noise = 0.0005; ///< read noise at unit gain, linear full scale, >= 0

  /// Throws OptionError naming the first bad value.
  void Validate() const;
  /// Reads the keys above from `node` (null = defaults; `what` names it in messages) and
  /// validates them.
  static ExposureOptions FromYaml(const YamlReader& reader, const YAML::Node& node,
                                  const std::string& what);
  nlohmann::ordered_json ToJson() const;
  /// Inverse of ToJson(); missing keys keep defaults. Throws std::runtime_error naming
  /// `source`.
  static ExposureOptions FromJson(const nlohmann::json& j, const std::string& source);
};

/// What auto-exposure did to one frame.
struct ExposureResult {
  double gain = 1;           ///< applied gain (1 when disabled)
  double mean_before = 0;    ///< mean grey level of the rendered image, 0..255
  double mean_after = 0;     ///< mean grey level of the exposed image, 0..255
};

/// Exposes `rgb` (CV_8UC3, any channel order: luminance weights assume R, G, B when
/// `bgr` is false) in place. Noise draws come from `rng` only. Throws
/// std::invalid_argument for another image type.
ExposureResult ApplyExposure(cv::Mat& rgb, const ExposureOptions& options, Rng& rng,
                             bool bgr = false);

/// Mean grey level (0..255) of an 8-bit image of 1 or 3 channels.
double MeanGrey(const cv::Mat& image);

}  // namespace mjr::sensor
