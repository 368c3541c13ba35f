#include "sensor/exposure.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/option_error.h"
#include "common/yaml_reader.h"

namespace mjr::sensor {

void ExposureOptions::Validate() const {
  RequireWithin("target", target, 0.01, 0.99);
  if (metering != "centre" && metering != "average")
    throw OptionError("metering", metering, "must be centre or average");
  RequireWithin("min_gain", min_gain, 1e-3, 1e3);
  RequireWithin("max_gain", max_gain, min_gain, 1e3);
  RequireWithin("gamma", gamma, 1, 3);
  if (full_well != 0) RequireWithin("full_well", full_well, 1, 1e7);
  RequireWithin("read_noise", read_noise, 0, 0.5);
}

ExposureOptions ExposureOptions::FromYaml(const YamlReader& reader, const YAML::Node& node,
                                          const std::string& what) {
  const YamlMap m = reader.Map(node, what,
                               {"auto", "target", "metering", "min_gain", "max_gain", "gamma",
                                "full_well", "read_noise"});
  ExposureOptions o;
  o.enabled = m.Bool("auto", o.enabled);
  o.target = m.Double("target", o.target);
  o.metering = m.String("metering", o.metering);
  o.min_gain = m.Double("min_gain", o.min_gain);
  o.max_gain = m.Double("max_gain", o.max_gain);
  o.gamma = m.Double("gamma", o.gamma);
  o.full_well = m.Double("full_well", o.full_well);
  o.read_noise = m.Double("read_noise", o.read_noise);
  m.Validate([&] { o.Validate(); });
  return o;
}

nlohmann::ordered_json ExposureOptions::ToJson() const {
  return {{"auto", enabled},       {"target", target},       {"metering", metering},
          {"min_gain", min_gain},  {"max_gain", max_gain},   {"gamma", gamma},
          {"full_well", full_well}, {"read_noise", read_noise}};
}

ExposureOptions ExposureOptions::FromJson(const nlohmann::json& j, const std::string& source) {
  ExposureOptions o;
  try {
    o.enabled = j.value("auto", o.enabled);
    o.target = j.value("target", o.target);
    o.metering = j.value("metering", o.metering);
    o.min_gain = j.value("min_gain", o.min_gain);
    o.max_gain = j.value("max_gain", o.max_gain);
    o.gamma = j.value("gamma", o.gamma);
    o.full_well = j.value("full_well", o.full_well);
    o.read_noise = j.value("read_noise", o.read_noise);
    o.Validate();
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": exposure: " + e.what());
  }
  return o;
}

double MeanGrey(const cv::Mat& image) {
  if (image.empty()) return 0;
  const cv::Scalar m = cv::mean(image);
  double s = 0;
  for (int c = 0; c < image.channels(); ++c) s += m[c];
  return s / image.channels();
}

namespace {

// Encoding of linear values: 65536 bins over [0, 1] (the first bin above 0 encodes to about
// 1.7 grey levels at gamma 2.2, finer than 8 bits need anywhere above it).
constexpr int kEncodeBins = 65536;

// The encoding table of `gamma`, built once per thread and gamma (every frame of a camera
// uses the same one; 65,537 pow calls are not per-frame work).
const std::vector<uint8_t>& EncodeTable(double gamma) {
  thread_local double built_for = 0;
  thread_local std::vector<uint8_t> table;
  if (table.empty() || built_for != gamma) {
    table.resize(kEncodeBins + 1);
    for (int i = 0; i <= kEncodeBins; ++i) {
      table[i] =
          cv::saturate_cast<uint8_t>(255.0 * std::pow(i / double(kEncodeBins), 1.0 / gamma));
    }
    built_for = gamma;
  }
  return table;
}

}  // namespace

ExposureResult ApplyExposure(cv::Mat& rgb, const ExposureOptions& options, Rng& rng, bool bgr) {
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument("ApplyExposure: expected a CV_8UC3 image, got type " +
                                std::to_string(rgb.type()));
  ExposureResult r;
  r.mean_before = MeanGrey(rgb);
  if (!options.enabled || rgb.empty()) {
    r.mean_after = r.mean_before;
    return r;
  }
  options.Validate();
  const double g = options.gamma;
  std::array<float, 256> decode;
  for (int v = 0; v < 256; ++v) decode[v] = static_cast<float>(std::pow(v / 255.0, g));

  // Metering.
  const int W = rgb.cols, H = rgb.rows;
  const bool centre = options.metering == "centre";
  const double cx = (W - 1) / 2.0, cy = (H - 1) / 2.0, half_diag = std::hypot(cx, cy) + 1e-9;
  const int ri = bgr ? 2 : 0, bi = bgr ? 0 : 2;
  double weighted = 0, weights = 0;
  for (int y = 0; y < H; ++y) {
    const uint8_t* p = rgb.ptr<uint8_t>(y);
    double row = 0, row_w = 0;
    for (int x = 0; x < W; ++x, p += 3) {
      const double lum = 0.2126 * decode[p[ri]] + 0.7152 * decode[p[1]] + 0.0722 * decode[p[bi]];
      double w = 1;
      if (centre) {
        const double rr = std::hypot(x - cx, y - cy) / half_diag;
        w = 1 + 3 * std::exp(-rr * rr / (2 * 0.3 * 0.3));
      }
      row += w * lum;
      row_w += w;
    }
    weighted += row;
    weights += row_w;
  }
  const double metered = weights > 0 ? weighted / weights : 0;
  const double want = std::pow(options.target, g);
  r.gain = metered > 0 ? std::clamp(want / metered, options.min_gain, options.max_gain)
                       : options.max_gain;

  const std::vector<uint8_t>& encode = EncodeTable(g);
  auto to_byte = [&](double lin) {
    const double c = std::clamp(lin, 0.0, 1.0);
    return encode[static_cast<int>(std::lround(c * kEncodeBins))];
  };
  const bool noisy = options.full_well > 0;
  const double shot = noisy ? r.gain / options.full_well : 0;
  const double read = r.gain * options.read_noise;
  for (int y = 0; y < H; ++y) {
    uint8_t* p = rgb.ptr<uint8_t>(y);
    for (int i = 0; i < W * 3; ++i) {
      const double clean = r.gain * decode[p[i]];
      double out = clean;
      if (noisy) out += rng.Normal(0, std::sqrt(shot * std::min(clean, 1.0) + read * read));
      p[i] = to_byte(out);
    }
  }
  r.mean_after = MeanGrey(rgb);
  return r;
}

}  // namespace mjr::sensor
