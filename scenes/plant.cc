#include "scenes/plant.h"

#include <cmath>
#include <stdexcept>

#include "scenes/asset_util.h"

namespace mjr::scenes {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;
using internal::Finish;
using internal::Prim;
using internal::Segment;

// Pots are lighter than the foliage: terracotta, white, grey, cream, blue glaze, black.
const std::vector<Vector3d> kPots = {{0.72, 0.38, 0.22}, {0.9, 0.9, 0.88},  {0.6, 0.6, 0.6},
                                     {0.85, 0.8, 0.65},  {0.3, 0.45, 0.65}, {0.55, 0.3, 0.2}};
// Leaf greens, all darker than any pot colour.
const std::vector<Vector3d> kLeaves = {
    {0.1, 0.32, 0.08}, {0.15, 0.38, 0.12}, {0.08, 0.25, 0.1}, {0.2, 0.35, 0.1}, {0.12, 0.3, 0.16}};

// A leaf: a flat ellipsoid of length len_m whose base is at `base` and which points along
// the horizontal direction `azimuth` (radians), tilted up by `elevation` (radians).
Geom Leaf(const std::string& name, const Vector3d& base, double azimuth, double elevation,
          double len, double width, const Vector4d& rgba, const std::string& material) {
  const Quaterniond q = Quaterniond(AngleAxisd(azimuth, Vector3d::UnitZ())) *
                        Quaterniond(AngleAxisd(-elevation, Vector3d::UnitY()));
  const Vector3d dir = q * Vector3d::UnitX();
  return Prim(name, "ellipsoid", {len / 2, width / 2, std::max(0.003, width * 0.06)},
              base + dir * (len / 2), q, rgba, material);
}

}  // namespace

const std::vector<std::string>& PlantDesigns() {
  static const std::vector<std::string> k = {"fern", "ficus", "palm", "cactus", "bush"};
  return k;
}

Body MakePlant(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options) {
  const std::string design = options.variant.empty() ? rng.Pick(PlantDesigns()) : options.variant;
  const std::string name = "plant:" + id;
  auto partn = [&](const std::string& what, int k, const std::string& p) {
    return name + "/" + what + "_" + std::to_string(k) + "/" + p;
  };
  double lo = 0.3, hi = 1.0;
  if (design == "ficus")
    lo = 1.0, hi = 2.2;
  else if (design == "palm")
    lo = 0.9, hi = 2.0;
  else if (design == "cactus")
    lo = 0.3, hi = 1.3;
  else if (design == "bush")
    lo = 0.4, hi = 1.2;
  else if (design != "fern")
    throw std::invalid_argument("plant '" + id + "': unknown design '" + design + "'");
  const double drawn = rng.Uniform(lo, hi);
  const double H = internal::Param(options.params, "height_m", drawn);
  if (!(H >= 0.2 && H <= 3.0))
    throw std::invalid_argument("plant '" + id + "': height_m " + std::to_string(H) +
                                " outside [0.2, 3]");

  Body b;
  b.name = name;
  const std::string matte = Finish(doc, "matte"), leafy = Finish(doc, "plastic");
  // Pot: round, tapered (two stacked cylinders) or square, with soil.
  const double pot_h = std::clamp(H * rng.Uniform(0.2, 0.3), 0.12, 0.5);
  const double pot_r = std::clamp(pot_h * rng.Uniform(0.55, 0.8), 0.07, 0.35);
  const Vector4d pot = internal::PickColour(rng, kPots);
  const int pot_shape = static_cast<int>(rng.UniformInt(0, 2));
  if (pot_shape == 0) {
    b.geoms.push_back(Prim(partn("pot", 0, "pot"), "cylinder", {pot_r, pot_h / 2},
                           {0, 0, pot_h / 2}, Quaterniond::Identity(), pot, matte));
  } else if (pot_shape == 1) {
    b.geoms.push_back(Prim(partn("pot", 0, "pot"), "cylinder", {pot_r * 0.78, pot_h * 0.3},
                           {0, 0, pot_h * 0.3}, Quaterniond::Identity(), pot, matte));
    b.geoms.push_back(Prim(partn("pot", 1, "pot"), "cylinder", {pot_r, pot_h * 0.2},
                           {0, 0, pot_h * 0.8}, Quaterniond::Identity(), pot, matte));
  } else {
    b.geoms.push_back(Prim(partn("pot", 0, "pot"), "box", {pot_r * 0.9, pot_r * 0.9, pot_h / 2},
                           {0, 0, pot_h / 2}, Quaterniond::Identity(), pot, matte));
  }
  b.geoms.push_back(Prim(partn("pot", 9, "pot"), "cylinder", {pot_r * 0.85, 0.01},
                         {0, 0, pot_h + 0.002}, Quaterniond::Identity(),
                         internal::Rgba(0.22, 0.15, 0.1), matte));
  const Vector4d green = internal::PickColour(rng, kLeaves, 0.15);
  auto leaf_colour = [&]() { return internal::Shade(green, rng.Uniform(0.8, 1.2)); };
  const Vector3d top(0, 0, pot_h);
  int k = 0;

  if (design == "fern") {
    // Many long narrow fronds arching out of the pot.
    const int n = static_cast<int>(rng.UniformInt(22, 36));
    const double len = (H - pot_h) * rng.Uniform(1.0, 1.3);
    for (int i = 0; i < n; ++i) {
      const double az = 2 * M_PI * (i + rng.Uniform(0, 0.8)) / n;
      const double el = rng.Uniform(0.35, 1.2);
      const double l = len * rng.Uniform(0.6, 1.0) * (0.6 + 0.4 * std::sin(el));
      const double wf = rng.Uniform(0.15, 0.25);
      const Vector4d col = leaf_colour();
      b.geoms.push_back(Leaf(partn("leaf", k++, "foliage"), top + Vector3d(0, 0, 0.01), az, el, l,
                             l * wf, col, leafy));
    }
  } else if (design == "ficus" || design == "bush") {
    // A trunk (ficus) and a crown of many small leaves in an ellipsoidal canopy.
    const bool tree = design == "ficus";
    const double crown_r = tree ? (H - pot_h) * rng.Uniform(0.22, 0.3) : (H - pot_h) * 0.5;
    const double crown_z = tree ? H - crown_r : pot_h + crown_r;
    if (tree) {
      const Vector4d bark = internal::Rgba(0.35, 0.25, 0.15);
      b.geoms.push_back(
          Segment(partn("trunk", 0, "foliage"), top, {0, 0, crown_z}, 0.025, bark, matte));
    }
    const int n = static_cast<int>(rng.UniformInt(36, 54));
    const double leaf_len = std::clamp(crown_r * 0.75, 0.08, 0.3);
    for (int i = 0; i < n; ++i) {
      // Golden-angle spiral over the crown's surface, jittered.
      const double t = (i + 0.5) / n;
      const double el = std::asin(2 * t - 1);
      const double az = i * 2.39996 + rng.Uniform(-0.3, 0.3);
      const double rr = crown_r * rng.Uniform(0.55, 0.95);
      const Vector3d p(rr * std::cos(el) * std::cos(az), rr * std::cos(el) * std::sin(az),
                       crown_z + rr * 0.9 * std::sin(el));
      const double tilt = rng.Uniform(-0.4, 0.6);
      const double lf = rng.Uniform(0.8, 1.2);
      const Vector4d col = leaf_colour();
      b.geoms.push_back(Leaf(partn("leaf", k++, "foliage"), p, az, tilt, leaf_len * lf,
                             leaf_len * 0.5, col, leafy));
    }
  } else if (design == "palm") {
    // Several stems, each ending in a large arching frond.
    const int n = static_cast<int>(rng.UniformInt(7, 11));
    const Vector4d stem = internal::Shade(green, 0.8);
    for (int i = 0; i < n; ++i) {
      const double az = 2 * M_PI * (i + rng.Uniform(0, 0.6)) / n;
      const double h = (H - pot_h) * rng.Uniform(0.45, 0.7);
      const double lean = rng.Uniform(0.05, 0.25) * (H - pot_h);
      const Vector3d tip(lean * std::cos(az), lean * std::sin(az), pot_h + h);
      b.geoms.push_back(Segment(partn("stem", i, "foliage"), top, tip, 0.008, stem, matte));
      const double l = (H - pot_h) * rng.Uniform(0.45, 0.6);
      const double e1 = rng.Uniform(0.0, 0.5);
      const Vector4d c1 = leaf_colour();
      b.geoms.push_back(Leaf(partn("leaf", k++, "foliage"), tip, az, e1, l, l * 0.35, c1, leafy));
      const double e2 = rng.Uniform(-0.1, 0.4);
      const Vector4d c2 = leaf_colour();
      b.geoms.push_back(
          Leaf(partn("leaf", k++, "foliage"), tip, az + 0.5, e2, l * 0.7, l * 0.25, c2, leafy));
    }
  } else {  // cactus: a ribbed column with arms, and a few pads at its foot
    const double r = std::clamp(H * 0.08, 0.04, 0.12);
    const Vector4d c = internal::Shade(green, 1.1);
    b.geoms.push_back(Segment(partn("stem", 0, "foliage"), top, {0, 0, H - r}, r, c, matte));
    const int arms = static_cast<int>(rng.UniformInt(0, 3));
    for (int i = 0; i < arms; ++i) {
      const double az = 2 * M_PI * i / std::max(1, arms) + rng.Uniform(-0.4, 0.4);
      const double z = pot_h + (H - pot_h) * rng.Uniform(0.3, 0.6);
      const double out = r * rng.Uniform(1.8, 2.6);
      const Vector3d elbow(out * std::cos(az), out * std::sin(az), z);
      b.geoms.push_back(
          Segment(partn("stem", 1 + 2 * i, "foliage"), {0, 0, z}, elbow, r * 0.6, c, matte));
      const double up = std::min(H - r * 0.6 - z, (H - pot_h) * rng.Uniform(0.2, 0.35));
      b.geoms.push_back(Segment(partn("stem", 2 + 2 * i, "foliage"), elbow,
                                elbow + Vector3d(0, 0, up), r * 0.6, c, matte));
    }
    const int spines = 12;  // dark dots standing in for areoles
    for (int i = 0; i < spines; ++i) {
      const double az = 2 * M_PI * i / spines;
      const double z = pot_h + (H - pot_h - r) * (i + 0.5) / spines;
      b.geoms.push_back(Prim("", "sphere", {r * 0.12},
                             {r * std::cos(az * 5), r * std::sin(az * 5), z},
                             Quaterniond::Identity(), internal::Shade(c, 0.5), matte));
    }
  }
  internal::GroundAndCentre(b, doc);
  return b;
}

}  // namespace mjr::scenes
