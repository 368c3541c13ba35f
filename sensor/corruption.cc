#include "sensor/corruption.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "common/option_error.h"
#include "sensor/dust.h"

namespace mjr::sensor {
namespace {

std::string ValueText(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + Num(x);
  return s;
}

// A value in [0, 1] as the nearest grey level, clipped (NaN gives 0).
inline uint8_t ToByte(double x) {
  if (!(x > 0)) return 0;
  if (x >= 1) return 255;
  return static_cast<uint8_t>(x * 255.0 + 0.5);
}

// out = f(x, channel) for every value x = v / 255 of `image`, in row-major order with the
// channels interleaved (the order of the random draws).
template <typename F>
cv::Mat MapValues(const cv::Mat& image, F&& f) {
  cv::Mat out(image.size(), image.type());
  const int channels = image.channels(), n = image.cols * channels;
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int i = 0; i < n; ++i) o[i] = ToByte(f(in[i] / 255.0, i % channels));
  }
  return out;
}

// The image as doubles in [0, 1], and back to bytes.
cv::Mat ToUnit(const cv::Mat& image) {
  cv::Mat f;
  image.convertTo(f, CV_MAKETYPE(CV_64F, image.channels()), 1.0 / 255.0);
  return f;
}

cv::Mat FromUnit(const cv::Mat& f) {
  cv::Mat out(f.size(), CV_MAKETYPE(CV_8U, f.channels()));
  const int n = f.cols * f.channels();
  for (int y = 0; y < f.rows; ++y) {
    const double* in = f.ptr<double>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int i = 0; i < n; ++i) o[i] = ToByte(in[i]);
  }
  return out;
}

// The Poisson distribution of mean `lambda` as a cumulative table over k = first ..
// first + size - 1, covering all but ~1e-15 of the mass (the last entry is the covered mass).
struct PoissonTable {
  int64_t first = 0;
  std::vector<double> cdf;
};

PoissonTable MakePoissonTable(double lambda) {
  PoissonTable t;
  if (lambda <= 0) {
    t.cdf = {1.0};
    return t;
  }
  const double spread = 9 * std::sqrt(lambda) + 12;
  t.first = std::max<int64_t>(0, static_cast<int64_t>(std::floor(lambda - spread)));
  const int64_t last = static_cast<int64_t>(std::ceil(lambda + spread));
  const double log_lambda = std::log(lambda);
  double sum = 0;
  for (int64_t k = t.first; k <= last; ++k) {
    sum += std::exp(double(k) * log_lambda - lambda - std::lgamma(double(k) + 1));
    t.cdf.push_back(sum);
  }
  return t;
}

// One uniform draw turned into a Poisson count through the table.
int64_t DrawPoisson(const PoissonTable& t, Rng& rng) {
  const double u = rng.Uniform() * t.cdf.back();
  const auto it = std::upper_bound(t.cdf.begin(), t.cdf.end(), u);
  const int64_t i = std::min<int64_t>(it - t.cdf.begin(), int64_t(t.cdf.size()) - 1);
  return t.first + i;
}

// Normalised disk of `radius`, smoothed by a Gaussian of `alias_sigma` (3 x 3 up to radius
// 8, 5 x 5 above), with room around it so the smoothing is not cut off.
cv::Mat DiskKernel(double radius, double alias_sigma) {
  const int r = static_cast<int>(std::floor(radius));
  const int g = alias_sigma > 0 ? (radius <= 8 ? 1 : 2) : 0;
  const int half = r + g;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_64F);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= radius * radius) k.at<double>(half + dy, half + dx) = 1;
    }
  }
  if (g > 0) {
    cv::GaussianBlur(k, k, cv::Size(2 * g + 1, 2 * g + 1), alias_sigma, alias_sigma,
                     cv::BORDER_CONSTANT);
  }
  return k / cv::sum(k)[0];
}

// The one-sided line kernel of MotionBlur: taps i = 0 .. 2 radius along the angle, each
// split bilinearly over the four pixels around its position.
cv::Mat LineKernel(int radius, double sigma, double angle_deg) {
  const int taps = 2 * radius + 1;
  const int half = taps;  // the farthest tap lies at 2 radius; its bilinear neighbour one more
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_64F);
  const double a = angle_deg * M_PI / 180.0;
  const double ux = std::cos(a), uy = -std::sin(a);  // y grows downwards
  double total = 0;
  for (int i = 0; i < taps; ++i) {
    const double w = std::exp(-double(i) * i / (2 * sigma * sigma));
    const double px = half + i * ux, py = half + i * uy;
    const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
    const double fx = px - x0, fy = py - y0;
    k.at<double>(y0, x0) += w * (1 - fx) * (1 - fy);
    k.at<double>(y0, x0 + 1) += w * fx * (1 - fy);
    k.at<double>(y0 + 1, x0) += w * (1 - fx) * fy;
    k.at<double>(y0 + 1, x0 + 1) += w * fx * fy;
    total += w;
  }
  return k / total;
}

// Correlation of the image (in [0, 1]) with `kernel` centred on its middle.
cv::Mat Filter(const cv::Mat& image, const cv::Mat& kernel) {
  cv::Mat f = ToUnit(image);
  cv::filter2D(f, f, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
  return FromUnit(f);
}

}  // namespace

// ---- The corruptions ----------------------------------------------------------------

cv::Mat AddGaussianNoise(const cv::Mat& image, double sigma, Rng& rng) {
  RequireImage(image, "gaussian_noise");
  RequireWithin("sigma", sigma, 0, 1);
  return MapValues(image, [&](double x, int) { return x + rng.Normal(0, sigma); });
}

namespace {

// Marsaglia & Tsang's ziggurat for the standard normal (J. Stat. Softw. 5(8), 2000): 128
// layers of equal area v under exp(-x²/2), the base layer with the tail beyond r. The tables
// are theirs, built from r and v; the draws take the layer from bits 32-38 of one 64-bit
// draw and the signed abscissa from bits 0-31 (the original used the same bits for both).
struct ZigguratTables {
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  uint32_t k[128];  // |hz| below k[i]: inside layer i's rectangle, accept at once
  double w[128];    // abscissa per unit of hz in layer i
  double f[128];    // exp(-x_i² / 2) at layer i's edge
  ZigguratTables() {
    const double m = 2147483648.0;  // 2^31
    double d = kR, t = kR;
    const double q = kV / std::exp(-0.5 * d * d);
    k[0] = static_cast<uint32_t>(d / q * m);
    k[1] = 0;
    w[0] = q / m;
    w[127] = d / m;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * d * d);
    for (int i = 126; i >= 1; --i) {
      d = std::sqrt(-2.0 * std::log(kV / d + std::exp(-0.5 * d * d)));
      k[i + 1] = static_cast<uint32_t>(d / t * m);
      t = d;
      f[i] = std::exp(-0.5 * d * d);
      w[i] = d / m;
    }
  }
};

const ZigguratTables& Zig() {
  static const ZigguratTables tables;
  return tables;
}

}  // namespace

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void RequireImage(const cv::Mat& image, const std::string& what) {
  if (image.empty()) throw std::invalid_argument(what + ": the image is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw std::invalid_argument(what +
                                ": expected an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image, got " +
                                cv::typeToString(image.type()));
  }
}

double ZigguratNormal(Rng& rng) {
  const ZigguratTables& z = Zig();
  for (;;) {
    const uint64_t u = rng.NextU64();
    const int32_t hz = static_cast<int32_t>(static_cast<uint32_t>(u));
    const int i = static_cast<int>((u >> 32) & 127);
    const uint32_t a = static_cast<uint32_t>(hz < 0 ? -static_cast<int64_t>(hz) : hz);
    const double x = hz * z.w[i];
    if (a < z.k[i]) return x;
    if (i == 0) {
      // The tail beyond r, by Marsaglia's exponential method.
      double tx, ty;
      do {
        tx = -std::log(1.0 - rng.Uniform()) / ZigguratTables::kR;
        ty = -std::log(1.0 - rng.Uniform());
      } while (ty + ty < tx * tx);
      return hz > 0 ? ZigguratTables::kR + tx : -ZigguratTables::kR - tx;
    }
    // The wedge between the rectangle and the curve.
    if (z.f[i] + rng.Uniform() * (z.f[i - 1] - z.f[i]) < std::exp(-0.5 * x * x)) return x;
  }
}

cv::Mat AddSensorNoise(const cv::Mat& image, double photons, double read_sigma, Rng& rng) {
  RequireImage(image, "sensor_noise");
  RequireWithin("photons", photons, 1, 1e6);
  RequireWithin("read_sigma", read_sigma, 0, 1);
  // σ per grey level, looked up: 256 square roots instead of one per value.
  double sigma[256];
  for (int v = 0; v < 256; ++v) sigma[v] = std::sqrt(v / 255.0 / photons + read_sigma * read_sigma);
  cv::Mat out(image.size(), image.type());
  const int n = image.cols * image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int i = 0; i < n; ++i) o[i] = ToByte(in[i] / 255.0 + sigma[in[i]] * ZigguratNormal(rng));
  }
  return out;
}

cv::Mat AddShotNoise(const cv::Mat& image, double photons, Rng& rng) {
  RequireImage(image, "shot_noise");
  RequireWithin("photons", photons, 0.01, 1e4);
  // The 256 grey levels give 256 Poisson means; each table is built on first use.
  std::vector<PoissonTable> tables(256);
  std::vector<bool> built(256, false);
  cv::Mat out(image.size(), image.type());
  const int n = image.cols * image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int i = 0; i < n; ++i) {
      const uint8_t v = in[i];
      if (!built[v]) {
        tables[v] = MakePoissonTable(v / 255.0 * photons);
        built[v] = true;
      }
      o[i] = ToByte(double(DrawPoisson(tables[v], rng)) / photons);
    }
  }
  return out;
}

cv::Mat AddImpulseNoise(const cv::Mat& image, double amount, Rng& rng) {
  RequireImage(image, "impulse_noise");
  RequireWithin("amount", amount, 0, 1);
  // One draw per value: below amount / 2 pepper, below amount salt.
  return MapValues(image, [&](double x, int) {
    const double u = rng.Uniform();
    return u < amount / 2 ? 0.0 : u < amount ? 1.0 : x;
  });
}

cv::Mat AddSpeckleNoise(const cv::Mat& image, double sigma, Rng& rng) {
  RequireImage(image, "speckle_noise");
  RequireWithin("sigma", sigma, 0, 5);
  return MapValues(image, [&](double x, int) { return x + x * rng.Normal(0, sigma); });
}

cv::Mat DefocusBlur(const cv::Mat& image, double radius, double alias_sigma) {
  RequireImage(image, "defocus_blur");
  RequireWithin("radius", radius, 0, 50);
  RequireWithin("alias_sigma", alias_sigma, 0, 5);
  return Filter(image, DiskKernel(radius, alias_sigma));
}

cv::Mat MotionBlur(const cv::Mat& image, int radius, double sigma, double angle_deg) {
  RequireImage(image, "motion_blur");
  RequireWithin("radius", radius, 0, 100);
  RequireWithin("sigma", sigma, 0.01, 100);
  RequireWithin("angle_deg", angle_deg, -360, 360);
  return Filter(image, LineKernel(radius, sigma, angle_deg));
}

cv::Mat ApplyGaussianBlur(const cv::Mat& image, double sigma) {
  RequireImage(image, "gaussian_blur");
  RequireWithin("sigma", sigma, 0, 50);
  if (sigma == 0) return image.clone();
  const int half = static_cast<int>(std::ceil(4 * sigma));
  cv::Mat f = ToUnit(image);
  cv::GaussianBlur(f, f, cv::Size(2 * half + 1, 2 * half + 1), sigma, sigma, cv::BORDER_REPLICATE);
  return FromUnit(f);
}

cv::Mat JpegCompress(const cv::Mat& image, int quality) {
  RequireImage(image, "jpeg");
  RequireWithin("quality", quality, 1, 100);
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("jpeg: OpenCV could not encode the image");
  cv::Mat out = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (out.empty() || out.size() != image.size() || out.type() != image.type())
    throw std::runtime_error("jpeg: OpenCV could not decode its own JPEG");
  return out;
}

cv::Mat ScaleContrast(const cv::Mat& image, double factor) {
  RequireImage(image, "contrast");
  RequireWithin("factor", factor, 0, 10);
  const cv::Scalar mean = cv::mean(image) / 255.0;
  return MapValues(image, [&](double x, int c) { return (x - mean[c]) * factor + mean[c]; });
}

cv::Mat AddBrightness(const cv::Mat& image, double delta) {
  RequireImage(image, "brightness");
  RequireWithin("delta", delta, -1, 1);
  cv::Mat out(image.size(), image.type());
  const int channels = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < image.cols; ++x, in += channels, o += channels) {
      // Hue and saturation fixed: every channel scales with the value V = max.
      const uint8_t vmax = channels == 1 ? in[0] : std::max({in[0], in[1], in[2]});
      const double v = vmax / 255.0;
      const double v2 = std::clamp(v + delta, 0.0, 1.0);
      for (int c = 0; c < channels; ++c) o[c] = ToByte(vmax == 0 ? v2 : in[c] / 255.0 * (v2 / v));
    }
  }
  return out;
}

cv::Mat Pixelate(const cv::Mat& image, double scale) {
  RequireImage(image, "pixelate");
  RequireWithin("scale", scale, 1e-3, 1);
  // The small epsilon keeps 0.3 * 160 at 48 whatever the product rounds to.
  const int w = std::max(1, static_cast<int>(std::floor(scale * image.cols + 1e-9)));
  const int h = std::max(1, static_cast<int>(std::floor(scale * image.rows + 1e-9)));
  if (w == image.cols && h == image.rows) return image.clone();
  cv::Mat small, out;
  cv::resize(image, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::resize(small, out, image.size(), 0, 0, cv::INTER_NEAREST);
  return out;
}

cv::Mat PlasmaFractal(int size, double decay, Rng& rng) {
  if (size < 2 || (size & (size - 1)) != 0)
    throw std::invalid_argument("PlasmaFractal: size must be a power of two >= 2, got " +
                                std::to_string(size));
  RequireWithin("decay", decay, 1, 10);
  const int n = size;
  cv::Mat m = cv::Mat::zeros(n, n, CV_64F);
  auto at = [&](int y, int x) -> double& { return m.at<double>((y + n) % n, (x + n) % n); };
  // The grid wraps: its single corner (0, 0) stays 0 and every step halves the squares.
  double wibble = 100;
  for (int step = n; step >= 2; step /= 2) {
    const int h = step / 2;
    wibble /= decay;
    // Square step: each square's centre from its four corners.
    for (int y = 0; y < n; y += step) {
      for (int x = 0; x < n; x += step) {
        const double mean =
            (at(y, x) + at(y, x + step) + at(y + step, x) + at(y + step, x + step)) / 4;
        at(y + h, x + h) = mean + rng.Uniform(-wibble, wibble);
      }
    }
    // Diamond step: each edge's midpoint from its two ends and the two centres beside it;
    // first the horizontal edges' midpoints, then the vertical ones'.
    for (int y = 0; y < n; y += step) {
      for (int x = 0; x < n; x += step) {
        const double mean = (at(y, x) + at(y, x + step) + at(y - h, x + h) + at(y + h, x + h)) / 4;
        at(y, x + h) = mean + rng.Uniform(-wibble, wibble);
      }
    }
    for (int y = 0; y < n; y += step) {
      for (int x = 0; x < n; x += step) {
        const double mean = (at(y, x) + at(y + step, x) + at(y + h, x - h) + at(y + h, x + h)) / 4;
        at(y + h, x) = mean + rng.Uniform(-wibble, wibble);
      }
    }
  }
  // Spread over [0, 1].
  double lo = 0, hi = 0;
  cv::minMaxLoc(m, &lo, &hi);
  m -= lo;
  if (hi > lo) m /= (hi - lo);
  return m;
}

cv::Mat AddFog(const cv::Mat& image, double amount, double decay, Rng& rng) {
  RequireImage(image, "fog");
  RequireWithin("amount", amount, 0, 10);
  RequireWithin("decay", decay, 1, 10);
  int n = 2;
  while (n < std::max(image.cols, image.rows)) n *= 2;
  const cv::Mat fractal = PlasmaFractal(n, decay, rng);
  double lo = 0, hi = 0;
  cv::minMaxLoc(image.reshape(1), &lo, &hi);
  const double top = hi / 255.0;  // the image's largest value, M
  if (top + amount <= 0) return image.clone();
  const double gain = top / (top + amount);
  cv::Mat out(image.size(), image.type());
  const int channels = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    const double* f = fractal.ptr<double>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < image.cols; ++x) {
      for (int c = 0; c < channels; ++c, ++in, ++o)
        *o = ToByte((*in / 255.0 + amount * f[x]) * gain);
    }
  }
  return out;
}

cv::Mat DepthHaze(const cv::Mat& image, const cv::Mat& depth_m, double visibility_m,
                  const cv::Scalar& airlight_bgr) {
  RequireImage(image, "depth_haze");
  if (depth_m.type() != CV_32FC1 || depth_m.size() != image.size()) {
    throw std::invalid_argument(
        "depth_haze: the depth image must be CV_32FC1 (metres) of the image's size " +
        std::to_string(image.cols) + "x" + std::to_string(image.rows) + ", got " +
        (depth_m.empty() ? std::string("an empty one")
                         : cv::typeToString(depth_m.type()) + " " + std::to_string(depth_m.cols) +
                               "x" + std::to_string(depth_m.rows)));
  }
  RequireWithin("visibility_m", visibility_m, 0.01, 1e6);
  for (int c = 0; c < 3; ++c) RequireWithin("airlight", airlight_bgr[c], 0, 255);
  const double beta = kKoschmieder / visibility_m;
  const int channels = image.channels();
  double air[3];
  if (channels == 1) {
    air[0] = (0.114 * airlight_bgr[0] + 0.587 * airlight_bgr[1] + 0.299 * airlight_bgr[2]) / 255.0;
  } else {
    for (int c = 0; c < 3; ++c) air[c] = airlight_bgr[c] / 255.0;
  }
  cv::Mat out(image.size(), image.type());
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(y);
    const float* d = depth_m.ptr<float>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < image.cols; ++x) {
      // No hit (0, negative, inf, NaN) is infinitely far: all airlight.
      const double t = (d[x] > 0 && std::isfinite(d[x])) ? std::exp(-beta * d[x]) : 0.0;
      for (int c = 0; c < channels; ++c, ++in, ++o) *o = ToByte(*in / 255.0 * t + air[c] * (1 - t));
    }
  }
  return out;
}

// ---- The registry -------------------------------------------------------------------

namespace {

using ApplyFn = std::function<cv::Mat(const cv::Mat& image, const CorruptionParams& p, Rng& rng,
                                      const cv::Mat* depth_m)>;

struct Entry {
  CorruptionInfo info;
  std::vector<CorruptionParams> severities;  // severity 1..5 at [0..4]
  ApplyFn apply;
};

double P(const CorruptionParams& p, const std::string& key) { return p.at(key).at(0); }

// An optional parameter, or its fallback.
double P(const CorruptionParams& p, const std::string& key, double fallback) {
  return p.count(key) ? P(p, key) : fallback;
}

// An optional BGR colour, or its fallback.
cv::Scalar Colour(const CorruptionParams& p, const std::string& key, const cv::Scalar& fallback) {
  if (!p.count(key)) return fallback;
  const std::vector<double>& c = p.at(key);
  return cv::Scalar(c[0], c[1], c[2]);
}

// Five severities of a one-parameter corruption.
std::vector<CorruptionParams> One(const std::string& key, std::vector<double> values) {
  std::vector<CorruptionParams> out;
  for (double v : values) out.push_back({{key, {v}}});
  return out;
}

// Five severities of a two-parameter corruption.
std::vector<CorruptionParams> Two(const std::string& k1, const std::string& k2,
                                  std::vector<std::pair<double, double>> values) {
  std::vector<CorruptionParams> out;
  for (const auto& [a, b] : values) out.push_back({{k1, {a}}, {k2, {b}}});
  return out;
}

const std::vector<Entry>& Registry() {
  static const std::vector<Entry> registry = [] {
    std::vector<Entry> r;
    r.push_back(
        {{.name = "gaussian_noise",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "sigma", .lo = 0, .hi = 1, .doc = "standard deviation, [0, 1] units"}}},
         One("sigma", {0.08, 0.12, 0.18, 0.26, 0.38}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           return AddGaussianNoise(im, P(p, "sigma"), rng);
         }});
    r.push_back(
        {{.name = "shot_noise",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "photons",
                .lo = 0.01,
                .hi = 1e4,
                .doc = "Poisson events at full scale (ImageNet-C's c); variance x / photons"}}},
         One("photons", {60, 25, 12, 5, 3}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           return AddShotNoise(im, P(p, "photons"), rng);
         }});
    r.push_back(
        {{.name = "impulse_noise",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "amount", .lo = 0, .hi = 1, .doc = "share of values set to 0 or 1"}}},
         One("amount", {0.03, 0.06, 0.09, 0.17, 0.27}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           return AddImpulseNoise(im, P(p, "amount"), rng);
         }});
    r.push_back({{.name = "speckle_noise",
                  .random = true,
                  .needs_depth = false,
                  .parameters = {{.key = "sigma", .lo = 0, .hi = 5, .doc = "x + x N(0, sigma)"}}},
                 One("sigma", {0.15, 0.20, 0.35, 0.45, 0.60}),
                 [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
                   return AddSpeckleNoise(im, P(p, "sigma"), rng);
                 }});
    r.push_back({{.name = "defocus_blur",
                  .random = false,
                  .needs_depth = false,
                  .parameters = {{.key = "radius", .lo = 0, .hi = 50, .doc = "disk radius, pixels"},
                                 {.key = "alias_sigma",
                                  .lo = 0,
                                  .hi = 5,
                                  .required = false,
                                  .doc = "Gaussian smoothing of the disk, pixels (absent: 0.5)"}}},
                 Two("radius", "alias_sigma", {{3, 0.1}, {4, 0.5}, {6, 0.5}, {8, 0.5}, {10, 0.5}}),
                 [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
                   return DefocusBlur(im, P(p, "radius"),
                                      p.count("alias_sigma") ? P(p, "alias_sigma") : 0.5);
                 }});
    r.push_back(
        {{.name = "motion_blur",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "radius",
                .lo = 0,
                .hi = 100,
                .integer = true,
                .doc = "taps at 0 .. 2 radius pixels"},
               {.key = "sigma",
                .lo = 0.01,
                .hi = 100,
                .doc = "Gaussian fall-off of the taps, pixels"},
               {.key = "angle_deg",
                .lo = -360,
                .hi = 360,
                .required = false,
                .doc =
                    "direction, degrees from +x counter-clockwise (absent: drawn in [-45, 45))"}}},
         Two("radius", "sigma", {{10, 3}, {15, 5}, {15, 8}, {15, 12}, {20, 15}}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           const double angle = p.count("angle_deg") ? P(p, "angle_deg") : rng.Uniform(-45, 45);
           return MotionBlur(im, static_cast<int>(P(p, "radius")), P(p, "sigma"), angle);
         }});
    r.push_back(
        {{.name = "gaussian_blur",
          .random = false,
          .needs_depth = false,
          .parameters = {{.key = "sigma", .lo = 0, .hi = 50, .doc = "standard deviation, pixels"}}},
         One("sigma", {1, 2, 3, 4, 6}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
           return ApplyGaussianBlur(im, P(p, "sigma"));
         }});
    r.push_back({{.name = "jpeg",
                  .random = false,
                  .needs_depth = false,
                  .parameters = {{.key = "quality",
                                  .lo = 1,
                                  .hi = 100,
                                  .integer = true,
                                  .doc = "JPEG quality, libjpeg's 1..100"}}},
                 One("quality", {25, 18, 15, 10, 7}),
                 [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
                   return JpegCompress(im, static_cast<int>(P(p, "quality")));
                 }});
    r.push_back(
        {{.name = "contrast",
          .random = false,
          .needs_depth = false,
          .parameters = {{.key = "factor", .lo = 0, .hi = 10, .doc = "(x - mean) factor + mean"}}},
         One("factor", {0.4, 0.3, 0.2, 0.1, 0.05}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
           return ScaleContrast(im, P(p, "factor"));
         }});
    r.push_back(
        {{.name = "brightness",
          .random = false,
          .needs_depth = false,
          .parameters =
              {{.key = "delta", .lo = -1, .hi = 1, .doc = "added to the HSV value, [0, 1] units"}}},
         One("delta", {0.1, 0.2, 0.3, 0.4, 0.5}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
           return AddBrightness(im, P(p, "delta"));
         }});
    r.push_back(
        {{.name = "pixelate",
          .random = false,
          .needs_depth = false,
          .parameters =
              {{.key = "scale", .lo = 1e-3, .hi = 1, .doc = "size of the reduced image, share"}}},
         One("scale", {0.6, 0.5, 0.4, 0.3, 0.25}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat*) {
           return Pixelate(im, P(p, "scale"));
         }});
    r.push_back(
        {{.name = "fog",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "amount", .lo = 0, .hi = 10, .doc = "weight of the fractal, [0, 1] units"},
               {.key = "decay",
                .lo = 1,
                .hi = 10,
                .doc = "fractal roughness: larger is smoother"}}},
         Two("amount", "decay", {{1.5, 2}, {2, 2}, {2.5, 1.7}, {2.5, 1.5}, {3, 1.4}}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           return AddFog(im, P(p, "amount"), P(p, "decay"), rng);
         }});
    {
      std::vector<CorruptionParams> haze = One("visibility_m", {60, 30, 15, 8, 4});
      r.push_back(
          {{.name = "depth_haze",
            .random = false,
            .needs_depth = true,
            .parameters = {{.key = "visibility_m",
                            .lo = 0.01,
                            .hi = 1e6,
                            .doc = "meteorological visibility, metres (beta = 3.912 / visibility)"},
                           {.key = "airlight",
                            .lo = 0,
                            .hi = 255,
                            .size = 3,
                            .required = false,
                            .doc =
                                "airlight colour [B, G, R], grey levels (absent: 150, 170, 185)"}}},
           haze,
           [](const cv::Mat& im, const CorruptionParams& p, Rng&, const cv::Mat* depth) {
             cv::Scalar air = kDustAirlightBgr;
             if (p.count("airlight")) {
               const std::vector<double>& a = p.at("airlight");
               air = cv::Scalar(a[0], a[1], a[2]);
             }
             return DepthHaze(im, *depth, P(p, "visibility_m"), air);
           }});
    }
    // Our dust and smoke models (sensor/dust.h).
    r.push_back(
        {{.name = "dust_particles",
          .random = true,
          .needs_depth = true,
          .parameters =
              {{.key = "density_per_m3", .lo = 0, .hi = 1e5, .doc = "motes per cubic metre"},
               {.key = "opacity", .lo = 0, .hi = 1, .doc = "alpha of a fully covered pixel"},
               {.key = "near_m",
                .lo = 0.01,
                .hi = 100,
                .required = false,
                .doc = "nearest mote depth, metres (absent: 0.2)"},
               {.key = "far_m",
                .lo = 0.01,
                .hi = 1000,
                .required = false,
                .doc = "farthest mote depth, metres, > near_m (absent: 8)"},
               {.key = "radius_min_m",
                .lo = 0,
                .hi = 0.1,
                .required = false,
                .doc = "smallest mote radius, metres (absent: 0.001)"},
               {.key = "radius_max_m",
                .lo = 0,
                .hi = 0.1,
                .required = false,
                .doc = "largest mote radius, metres, >= radius_min_m (absent: 0.004)"},
               {.key = "fovy_deg",
                .lo = 1,
                .hi = 170,
                .required = false,
                .doc = "the camera's vertical field of view, degrees (absent: the camera's "
                       "in a run or generate, else 45)"},
               {.key = "colour",
                .lo = 0,
                .hi = 255,
                .size = 3,
                .required = false,
                .doc = "lit mote colour [B, G, R], grey levels (absent: 185, 200, 215)"}}},
         Two("density_per_m3", "opacity",
             {{100, 0.4}, {200, 0.5}, {400, 0.6}, {800, 0.7}, {1600, 0.8}}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat* depth) {
           DustParticleOptions o;
           o.density_per_m3 = P(p, "density_per_m3");
           o.opacity = P(p, "opacity");
           o.near_m = P(p, "near_m", o.near_m);
           o.far_m = P(p, "far_m", o.far_m);
           o.radius_min_m = P(p, "radius_min_m", o.radius_min_m);
           o.radius_max_m = P(p, "radius_max_m", o.radius_max_m);
           o.fovy_deg = P(p, "fovy_deg", o.fovy_deg);
           o.colour_bgr = Colour(p, "colour", o.colour_bgr);
           return AddDustParticles(im, *depth, o, rng);
         }});
    r.push_back(
        {{.name = "smoke",
          .random = true,
          .needs_depth = true,
          .parameters =
              {{.key = "visibility_m",
                .lo = 0.01,
                .hi = 1e6,
                .doc = "mean meteorological visibility, metres (beta0 = 3.912 / visibility)"},
               {.key = "variation",
                .lo = 0,
                .hi = 1,
                .required = false,
                .doc = "density spans within [1 - v, 1 + v], mean 1 (absent: 0.5)"},
               {.key = "decay",
                .lo = 1,
                .hi = 10,
                .required = false,
                .doc = "fractal roughness of the density: larger is smoother (absent: 2)"},
               {.key = "max_depth_m",
                .lo = 0.01,
                .hi = 1e6,
                .required = false,
                .doc = "depth of the smoke, metres; no hit sees all of it (absent: 30)"},
               {.key = "colour",
                .lo = 0,
                .hi = 255,
                .size = 3,
                .required = false,
                .doc = "smoke colour [B, G, R], grey levels (absent: 95, 95, 100)"}}},
         One("visibility_m", {40, 20, 10, 5, 2.5}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat* depth) {
           SmokeOptions o;
           o.visibility_m = P(p, "visibility_m");
           o.variation = P(p, "variation", o.variation);
           o.decay = P(p, "decay", o.decay);
           o.max_depth_m = P(p, "max_depth_m", o.max_depth_m);
           o.colour_bgr = Colour(p, "colour", o.colour_bgr);
           return AddSmoke(im, *depth, o, rng);
         }});
    r.push_back(
        {{.name = "spatter",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "coverage", .lo = 0, .hi = 1, .doc = "share of the image under drops"},
               {.key = "drop_px",
                .lo = 0.5,
                .hi = 100,
                .required = false,
                .doc = "drop size: smoothing of the noise field, pixels (absent: 6)"},
               {.key = "blur_px",
                .lo = 0,
                .hi = 50,
                .required = false,
                .doc = "defocus of the drops' edges, Gaussian sigma, pixels (absent: 2)"},
               {.key = "opacity",
                .lo = 0,
                .hi = 1,
                .required = false,
                .doc = "alpha of a mud drop; dust drops have half (absent: 0.9)"},
               {.key = "mud_share",
                .lo = 0,
                .hi = 1,
                .required = false,
                .doc = "probability that a drop is mud rather than dust (absent: 0.5)"},
               {.key = "colour",
                .lo = 0,
                .hi = 255,
                .size = 3,
                .required = false,
                .doc = "mud colour [B, G, R], grey levels (absent: 30, 50, 75)"},
               {.key = "dust_colour",
                .lo = 0,
                .hi = 255,
                .size = 3,
                .required = false,
                .doc = "dust colour [B, G, R], grey levels (absent: 150, 170, 185)"}}},
         One("coverage", {0.03, 0.06, 0.10, 0.15, 0.22}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           SpatterOptions o;
           o.coverage = P(p, "coverage");
           o.drop_px = P(p, "drop_px", o.drop_px);
           o.blur_px = P(p, "blur_px", o.blur_px);
           o.opacity = P(p, "opacity", o.opacity);
           o.mud_share = P(p, "mud_share", o.mud_share);
           o.colour_bgr = Colour(p, "colour", o.colour_bgr);
           o.dust_colour_bgr = Colour(p, "dust_colour", o.dust_colour_bgr);
           return AddSpatter(im, o, rng);
         }});
    r.push_back(
        {{.name = "sensor_noise",
          .random = true,
          .needs_depth = false,
          .parameters =
              {{.key = "photons",
                .lo = 1,
                .hi = 1e6,
                .doc = "photon events at full scale: shot noise of variance x / photons"},
               {.key = "read_sigma", .lo = 0, .hi = 1, .doc = "read noise, [0, 1] units"}}},
         Two("photons", "read_sigma",
             {{2000, 0.004}, {1000, 0.008}, {500, 0.012}, {250, 0.016}, {125, 0.024}}),
         [](const cv::Mat& im, const CorruptionParams& p, Rng& rng, const cv::Mat*) {
           return AddSensorNoise(im, P(p, "photons"), P(p, "read_sigma"), rng);
         }});
    return r;
  }();
  return registry;
}

std::string KnownNames() {
  std::string s;
  for (const std::string& n : CorruptionNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const Entry& FindEntry(const std::string& name) {
  for (const Entry& e : Registry()) {
    if (e.info.name == name) return e;
  }
  throw std::invalid_argument("unknown corruption '" + name + "' (known: " + KnownNames() + ")");
}

void RequireSeverity(const std::string& name, int severity, int lo) {
  if (severity < lo || severity > kMaxSeverity) {
    throw std::invalid_argument(name + ": severity (" + std::to_string(severity) +
                                ") must be within [" + std::to_string(lo) + ", " +
                                std::to_string(kMaxSeverity) + "]");
  }
}

void RequireDepth(const cv::Mat* depth_m, const std::string& name) {
  if (depth_m == nullptr) {
    throw std::invalid_argument(name + ": needs a metric depth image (CV_32FC1, metres) of " +
                                "the image's size; none was given");
  }
}

}  // namespace

const std::vector<std::string>& CorruptionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Entry& e : Registry()) out.push_back(e.info.name);
    return out;
  }();
  return names;
}

const CorruptionInfo& FindCorruption(const std::string& name) { return FindEntry(name).info; }

CorruptionParams SeverityParams(const std::string& name, int severity) {
  const Entry& e = FindEntry(name);
  RequireSeverity(name, severity, 1);
  return e.severities.at(static_cast<size_t>(severity - 1));
}

void ValidateCorruptionParams(const std::string& name, const CorruptionParams& params) {
  const CorruptionInfo& info = FindEntry(name).info;
  std::string keys;
  for (const CorruptionParameter& q : info.parameters) keys += (keys.empty() ? "" : ", ") + q.key;
  for (const auto& [key, values] : params) {
    const auto q = std::find_if(info.parameters.begin(), info.parameters.end(),
                                [&k = key](const CorruptionParameter& p) { return p.key == k; });
    if (q == info.parameters.end())
      throw OptionError(key, ValueText(values),
                        "is not a parameter of " + name + " (" + keys + ")");
    if (static_cast<int>(values.size()) != q->size) {
      throw OptionError(
          key, ValueText(values),
          q->size == 1 ? "must be one number" : "must be " + std::to_string(q->size) + " numbers");
    }
    for (double v : values) {
      RequireWithin(key, v, q->lo, q->hi);
      if (q->integer && v != std::floor(v))
        throw OptionError(key, Num(v), "must be a whole number");
    }
  }
  for (const CorruptionParameter& q : info.parameters) {
    if (q.required && !params.count(q.key))
      throw OptionError(q.key, "missing", "must be given for " + name);
  }
}

cv::Mat Corrupt(const std::string& name, const cv::Mat& image, const CorruptionParams& params,
                Rng& rng, const cv::Mat* depth_m) {
  const Entry& e = FindEntry(name);
  RequireImage(image, name);
  try {
    ValidateCorruptionParams(name, params);
  } catch (const OptionError& err) {
    throw std::invalid_argument(name + ": " + err.what());
  }
  if (e.info.needs_depth) RequireDepth(depth_m, name);
  return e.apply(image, params, rng, depth_m);
}

cv::Mat Corrupt(const std::string& name, const cv::Mat& image, int severity, Rng& rng,
                const cv::Mat* depth_m) {
  FindEntry(name);
  RequireSeverity(name, severity, 0);
  RequireImage(image, name);
  if (severity == 0) return image.clone();
  return Corrupt(name, image, SeverityParams(name, severity), rng, depth_m);
}

cv::Mat Corrupt(const std::string& name, const cv::Mat& image, int severity, uint64_t seed,
                const cv::Mat* depth_m) {
  Rng rng(seed);
  return Corrupt(name, image, severity, rng, depth_m);
}

}  // namespace mjr::sensor
