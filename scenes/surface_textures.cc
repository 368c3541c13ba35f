#include "scenes/surface_textures.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "scenes/face_texture.h"
#include "scenes/mesh_builder.h"

namespace mjr::scenes {
namespace {

constexpr int kSize = 256;  // texture pixels per tile side

cv::Vec3d Jitter(Rng& rng, const cv::Vec3d& c, double amount) {
  const double f = 1.0 + rng.Uniform(-amount, amount);
  return c * f;
}
cv::Scalar Bgr(const cv::Vec3d& rgb) {
  return cv::Scalar(255 * rgb[2], 255 * rgb[1], 255 * rgb[0]);
}

// Adds smooth noise of amplitude `amp` (fraction of the value) at cell size `cell` pixels.
void AddNoise(cv::Mat& img, Rng& rng, double amp, int cell) {
  cv::Mat n = SmoothNoise(rng, img.cols, img.rows, cell);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double f = 1.0 + amp * n.at<float>(y, x);
      cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] * f);
    }
}

// Sprinkles `count` dots of radius 0-`r` pixels with colours around `c`.
void Speckle(cv::Mat& img, Rng& rng, int count, int r, const cv::Vec3d& c, double var) {
  for (int i = 0; i < count; ++i) {
    const int x = static_cast<int>(rng.Uniform(0, img.cols));
    const int y = static_cast<int>(rng.Uniform(0, img.rows));
    const int rad = static_cast<int>(rng.UniformInt(0, r));
    const cv::Vec3d col = Jitter(rng, c, var);
    cv::circle(img, cv::Point(x, y), rad, Bgr(col), -1, cv::LINE_8);
  }
}

cv::Mat Paint(const std::string& kind, Rng& rng) {
  cv::Mat img(kSize, kSize, CV_8UC3);
  auto pick = [&](const std::vector<cv::Vec3d>& v) { return Jitter(rng, rng.Pick(v), 0.08); };
  if (kind == "brick") {
    // 16 courses of 6.25 cm (brick + mortar) per metre; 4 bricks per course.
    const cv::Vec3d brick = pick({{0.6, 0.28, 0.2},
                                  {0.7, 0.4, 0.28},
                                  {0.5, 0.22, 0.16},
                                  {0.75, 0.6, 0.45},
                                  {0.45, 0.3, 0.25}});
    const cv::Vec3d mortar = pick({{0.75, 0.73, 0.7}, {0.55, 0.53, 0.5}, {0.85, 0.82, 0.75}});
    img.setTo(Bgr(mortar));
    const int rows = 16, cols = 4, ch = kSize / rows, cw = kSize / cols, m = 2;
    for (int r = 0; r < rows; ++r) {
      const int off = (r % 2) * cw / 2;
      for (int c = -1; c < cols; ++c) {
        const cv::Vec3d col = Jitter(rng, brick, 0.15);
        const int x0 = c * cw + off + m / 2;
        cv::rectangle(img, cv::Rect(x0, r * ch + m / 2, cw - m, ch - m), Bgr(col), -1);
      }
    }
    AddNoise(img, rng, 0.12, 4);
  } else if (kind == "concrete") {
    const cv::Vec3d base = pick({{0.6, 0.6, 0.58}, {0.5, 0.5, 0.5}, {0.68, 0.66, 0.62}});
    img.setTo(Bgr(base));
    AddNoise(img, rng, 0.12, 32);
    AddNoise(img, rng, 0.06, 4);
    Speckle(img, rng, 400, 1, base * 0.75, 0.1);
    // Formwork joints every half metre.
    cv::line(img, cv::Point(0, kSize / 2), cv::Point(kSize, kSize / 2), Bgr(base * 0.8), 1);
  } else if (kind == "tiles") {
    const cv::Vec3d tile = pick({{0.92, 0.92, 0.9},
                                 {0.75, 0.82, 0.85},
                                 {0.85, 0.8, 0.7},
                                 {0.3, 0.32, 0.35},
                                 {0.6, 0.7, 0.6}});
    const cv::Vec3d grout = tile * 0.7;
    img.setTo(Bgr(grout));
    const int n = rng.Bernoulli(0.5) ? 5 : 8;  // 20 cm or 12.5 cm tiles
    const int s = kSize / n;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        cv::rectangle(img, cv::Rect(c * s + 1, r * s + 1, s - 2, s - 2),
                      Bgr(Jitter(rng, tile, 0.04)), -1);
      }
    AddNoise(img, rng, 0.03, 8);
  } else if (kind == "plaster") {
    const cv::Vec3d base = pick({{0.9, 0.88, 0.82},
                                 {0.85, 0.8, 0.7},
                                 {0.8, 0.85, 0.8},
                                 {0.88, 0.82, 0.78},
                                 {0.75, 0.78, 0.85}});
    img.setTo(Bgr(base));
    AddNoise(img, rng, 0.05, 24);
    AddNoise(img, rng, 0.03, 3);
    if (rng.Bernoulli(0.5)) {  // a crack
      cv::Point p(static_cast<int>(rng.Uniform(0, kSize)), 0);
      for (int i = 0; i < 12; ++i) {
        const cv::Point q(p.x + static_cast<int>(rng.Uniform(-12, 12)), p.y + kSize / 12);
        cv::line(img, p, q, Bgr(base * 0.6), 1, cv::LINE_AA);
        p = q;
      }
    }
  } else if (kind == "wood_floor") {
    const cv::Vec3d wood =
        pick({{0.6, 0.42, 0.25}, {0.45, 0.3, 0.18}, {0.75, 0.6, 0.42}, {0.35, 0.22, 0.14}});
    const int planks = 8;  // 12.5 cm boards
    const int w = kSize / planks;
    for (int i = 0; i < planks; ++i) {
      const cv::Vec3d c = Jitter(rng, wood, 0.12);
      cv::rectangle(img, cv::Rect(0, i * w, kSize, w), Bgr(c), -1);
      const int joint = static_cast<int>(rng.Uniform(0, kSize));
      cv::line(img, cv::Point(joint, i * w), cv::Point(joint, (i + 1) * w), Bgr(c * 0.6), 1);
      cv::line(img, cv::Point(0, i * w), cv::Point(kSize, i * w), Bgr(c * 0.55), 1);
      for (int g = 0; g < 4; ++g) {  // grain
        const int y = i * w + static_cast<int>(rng.Uniform(2, w - 2));
        cv::line(img, cv::Point(0, y), cv::Point(kSize, y + static_cast<int>(rng.Uniform(-3, 3))),
                 Bgr(c * 0.85), 1, cv::LINE_AA);
      }
    }
    AddNoise(img, rng, 0.05, 6);
  } else if (kind == "asphalt") {
    const cv::Vec3d base = pick({{0.22, 0.22, 0.23}, {0.3, 0.3, 0.3}, {0.18, 0.18, 0.2}});
    img.setTo(Bgr(base));
    AddNoise(img, rng, 0.15, 16);
    Speckle(img, rng, 2500, 1, base * 1.8, 0.3);
    Speckle(img, rng, 800, 1, base * 0.5, 0.2);
  } else if (kind == "grass") {
    const cv::Vec3d base =
        pick({{0.22, 0.4, 0.12}, {0.3, 0.45, 0.15}, {0.35, 0.4, 0.18}, {0.4, 0.42, 0.2}});
    img.setTo(Bgr(base));
    AddNoise(img, rng, 0.2, 20);
    for (int i = 0; i < 2500; ++i) {  // blades
      const double v[4] = {rng.Uniform(0, kSize), rng.Uniform(0, kSize), rng.Uniform(-3, 3),
                           rng.Uniform(0.7, 1.35)};
      cv::line(img, cv::Point(static_cast<int>(v[0]), static_cast<int>(v[1])),
               cv::Point(static_cast<int>(v[0] + v[2]), static_cast<int>(v[1]) - 5),
               Bgr(base * v[3]), 1, cv::LINE_AA);
    }
  } else if (kind == "gravel") {
    const cv::Vec3d base = pick({{0.55, 0.52, 0.48}, {0.62, 0.58, 0.5}, {0.45, 0.45, 0.47}});
    img.setTo(Bgr(base * 0.7));
    for (int i = 0; i < 1800; ++i) {
      const double v[5] = {rng.Uniform(0, kSize), rng.Uniform(0, kSize), rng.Uniform(2, 5),
                           rng.Uniform(1.5, 4), rng.Uniform(0, 180)};
      const cv::Vec3d c = Jitter(rng, base, 0.25);
      cv::ellipse(img, cv::Point(static_cast<int>(v[0]), static_cast<int>(v[1])),
                  cv::Size(static_cast<int>(v[2]), static_cast<int>(v[3])), v[4], 0, 360, Bgr(c),
                  -1, cv::LINE_AA);
    }
  } else if (kind == "carpet") {
    const cv::Vec3d base = pick({{0.5, 0.15, 0.15},
                                 {0.2, 0.25, 0.45},
                                 {0.45, 0.45, 0.42},
                                 {0.3, 0.35, 0.25},
                                 {0.6, 0.5, 0.38}});
    img.setTo(Bgr(base));
    AddNoise(img, rng, 0.08, 2);
    AddNoise(img, rng, 0.08, 32);
    if (rng.Bernoulli(0.4)) {  // a simple pattern
      for (int i = 0; i < kSize; i += 32) {
        cv::line(img, cv::Point(i, 0), cv::Point(i, kSize), Bgr(base * 0.75), 2);
        cv::line(img, cv::Point(0, i), cv::Point(kSize, i), Bgr(base * 0.75), 2);
      }
    }
  } else {
    throw std::invalid_argument("unknown surface kind '" + kind + "'");
  }
  return img;
}

}  // namespace

std::vector<std::string> SurfaceKinds() {
  return {"brick",   "concrete", "tiles",  "plaster", "wood_floor",
          "asphalt", "grass",    "gravel", "carpet"};
}

std::string MakeSurfaceMaterial(MjcfDocument& doc, const std::string& kind, Rng& rng) {
  bool known = false;
  for (const auto& k : SurfaceKinds()) known = known || k == kind;
  if (!known) throw std::invalid_argument("unknown surface kind '" + kind + "'");
  const uint64_t seed = rng.NextU64();
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(seed));
  const std::string name = "surface_" + kind + "_" + hex;
  if (doc.HasMaterial(name)) return name;
  Rng paint_rng(seed);
  AddTexturedMaterial(doc, name, Paint(kind, paint_rng), kind == "tiles" ? 0.5 : 0.1,
                      kind == "tiles" ? 0.5 : 0.1);
  for (Material& m : doc.materials) {
    if (m.name == name) {
      m.texuniform = true;
      m.texrepeat = {1.0 / kSurfaceTileM, 1.0 / kSurfaceTileM};
    }
  }
  return name;
}

Geom MakeSurfaceBox(MjcfDocument& doc, const std::string& material, const Eigen::Vector3d& h) {
  if (!(h.minCoeff() > 0)) throw std::invalid_argument("MakeSurfaceBox: half sizes must be > 0");
  char buf[96];
  std::snprintf(buf, sizeof(buf), "surface_box_%lld_%lld_%lld", std::llround(h.x() * 1000),
                std::llround(h.y() * 1000), std::llround(h.z() * 1000));
  const std::string name = buf;
  if (!doc.FindMesh(name)) {
    TriMesh m;
    const double t = 1.0 / kSurfaceTileM;
    // Each face: corners counter-clockwise seen from outside, u along its first edge.
    auto face = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& du,
                    const Eigen::Vector3d& dv) {
      const double lu = du.norm() * t, lv = dv.norm() * t;
      const int a = m.Add(o, {0, 0}), b = m.Add(o + du, {lu, 0}), c = m.Add(o + du + dv, {lu, lv}),
                d = m.Add(o + dv, {0, lv});
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    };
    const double x = h.x(), y = h.y(), z = h.z();
    using V = Eigen::Vector3d;
    face(V(x, -y, -z), V(0, 2 * y, 0), V(0, 0, 2 * z));   // +x
    face(V(-x, y, -z), V(0, -2 * y, 0), V(0, 0, 2 * z));  // -x
    face(V(x, y, -z), V(-2 * x, 0, 0), V(0, 0, 2 * z));   // +y
    face(V(-x, -y, -z), V(2 * x, 0, 0), V(0, 0, 2 * z));  // -y
    face(V(-x, -y, z), V(2 * x, 0, 0), V(0, 2 * y, 0));   // +z
    face(V(-x, y, -z), V(2 * x, 0, 0), V(0, -2 * y, 0));  // -z
    AddMesh(doc, name, m);
  }
  Geom g;
  g.type = "mesh";
  g.mesh = name;
  g.material = material;
  return g;
}

}  // namespace mjr::scenes
