#include "scenes/chair.h"

#include <cmath>
#include <stdexcept>

#include "scenes/asset_util.h"

namespace mjr::scenes {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;
using internal::Finish;
using internal::Prim;
using internal::Segment;

const std::vector<Vector3d> kWoods = {
    {0.55, 0.36, 0.2}, {0.4, 0.25, 0.13}, {0.7, 0.52, 0.32}, {0.3, 0.18, 0.1}, {0.78, 0.65, 0.45}};
const std::vector<Vector3d> kFabrics = {{0.1, 0.1, 0.12}, {0.3, 0.3, 0.33}, {0.15, 0.2, 0.45},
                                        {0.5, 0.12, 0.1}, {0.25, 0.4, 0.3}, {0.6, 0.5, 0.35},
                                        {0.45, 0.3, 0.45}};
const std::vector<Vector3d> kPlastics = {{0.92, 0.92, 0.9}, {0.15, 0.45, 0.2}, {0.75, 0.12, 0.1},
                                         {0.15, 0.3, 0.65}, {0.9, 0.7, 0.1},   {0.2, 0.2, 0.2},
                                         {0.95, 0.5, 0.15}};
const std::vector<Vector3d> kMetals = {{0.6, 0.6, 0.62}, {0.2, 0.2, 0.22}, {0.45, 0.45, 0.5}};

Quaterniond AboutY(double a) { return Quaterniond(Eigen::AngleAxisd(a, Vector3d::UnitY())); }

}  // namespace

const std::vector<std::string>& ChairDesigns() {
  static const std::vector<std::string> k = {"wooden",   "office",  "plastic",
                                             "armchair", "folding", "stool"};
  return k;
}

Body MakeChair(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options) {
  const std::string design = options.variant.empty() ? rng.Pick(ChairDesigns()) : options.variant;
  const std::string name = "chair:" + id;
  auto part = [&](const std::string& p) { return name + "/" + p; };
  // part(k, p): the k-th geom of part p.
  auto partn = [&](const std::string& p, int k) {
    return name + "/" + p + "_" + std::to_string(k) + "/" + p;
  };
  Body b;
  b.name = name;
  auto add = [&](Geom g) { b.geoms.push_back(std::move(g)); };
  const double seat_h_drawn = rng.Uniform(0.42, 0.5);
  const double w = rng.Uniform(0.40, 0.50), d = rng.Uniform(0.38, 0.48);
  const double back_h = rng.Uniform(0.32, 0.5);
  const double recline = rng.Uniform(0.05, 0.2);  // radians
  const std::string wood = Finish(doc, "wood"), cloth = Finish(doc, "cloth"),
                    plastic = Finish(doc, "plastic"), metal = Finish(doc, "metal");

  if (design == "wooden") {
    const double h = internal::Param(options.params, "seat_height_m", seat_h_drawn);
    const Vector4d c = internal::PickColour(rng, kWoods);
    const double leg = rng.Uniform(0.018, 0.028), t = 0.025;
    add(Prim(part("seat"), "box", {d / 2, w / 2, t / 2}, {0, 0, h - t / 2}, Quaterniond::Identity(),
             c, wood));
    int k = 0;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const double top = sx < 0 ? h + back_h : h - t;  // rear legs rise into the back posts
        add(Prim(partn("leg", k++), "box", {leg, leg, top / 2},
                 {sx * (d / 2 - leg), sy * (w / 2 - leg), top / 2}, Quaterniond::Identity(), c,
                 wood));
      }
    const int slats = static_cast<int>(rng.UniformInt(1, 3));
    for (int i = 0; i < slats; ++i) {
      const double z = h + back_h * (1.0 - 0.28 * i) - 0.04;
      add(Prim(partn("back", i), "box", {0.012, w / 2 - leg, 0.035}, {-(d / 2 - leg), 0, z},
               Quaterniond::Identity(), c, wood));
    }
    for (double sy : {-1.0, 1.0}) {  // side stretchers
      add(Prim("", "box", {d / 2 - leg, 0.01, 0.012}, {0, sy * (w / 2 - leg), h * 0.3},
               Quaterniond::Identity(), c, wood));
    }
  } else if (design == "office") {
    const double h = internal::Param(options.params, "seat_height_m", seat_h_drawn);
    const Vector4d fabric = internal::PickColour(rng, kFabrics);
    const Vector4d frame = internal::PickColour(rng, kMetals);
    const double R = rng.Uniform(0.28, 0.34);  // star base radius
    const double cushion = 0.06;
    add(Prim(part("seat"), "box", {d / 2, w / 2 + 0.02, cushion / 2}, {0.02, 0, h - cushion / 2},
             Quaterniond::Identity(), fabric, cloth));
    add(Segment(partn("base", 0), {0, 0, 0.1}, {0, 0, h - cushion}, 0.028, frame, metal,
                "cylinder"));
    for (int i = 0; i < 5; ++i) {
      const double a = 2 * M_PI * i / 5 + 0.3;
      const Vector3d tip(R * std::cos(a), R * std::sin(a), 0.065);
      add(Segment(partn("base", i + 1), {0, 0, 0.1}, tip, 0.018, frame, metal));
      add(Prim(partn("caster", i), "sphere", {0.03}, Vector3d(tip.x(), tip.y(), 0.03),
               Quaterniond::Identity(), internal::Rgba(0.08, 0.08, 0.08), plastic));
    }
    const double bh = back_h + 0.1;
    add(Prim(part("back"), "box", {0.03, w / 2, bh / 2},
             {-d / 2 + 0.02 - std::sin(recline) * bh / 2, 0, h + 0.08 + bh / 2}, AboutY(-recline),
             fabric, cloth));
    add(Segment("", {-d / 2 + 0.06, 0, h - cushion}, {-d / 2 + 0.03, 0, h + 0.12}, 0.02, frame,
                metal));
    if (rng.Bernoulli(0.6)) {
      for (double sy : {-1.0, 1.0}) {
        const double y = sy * (w / 2 + 0.04);
        add(Segment(partn("armrest", sy > 0 ? 0 : 1), {-d / 4, y, h + 0.2}, {d / 3, y, h + 0.2},
                    0.025, frame, plastic));
        add(Segment("", {0, y, h}, {0, y, h + 0.2}, 0.012, frame, metal));
      }
    }
  } else if (design == "plastic") {
    const double h = internal::Param(options.params, "seat_height_m", seat_h_drawn - 0.02);
    const Vector4d c = internal::PickColour(rng, kPlastics);
    const double splay = rng.Uniform(0.02, 0.05);
    add(Prim(part("seat"), "box", {d / 2, w / 2, 0.015}, {0, 0, h - 0.015}, Quaterniond::Identity(),
             c, plastic));
    int k = 0;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        add(Segment(partn("leg", k++), {sx * (d / 2 - 0.04), sy * (w / 2 - 0.04), h - 0.03},
                    {sx * (d / 2 - 0.04 + splay), sy * (w / 2 - 0.04 + splay), 0.02}, 0.02, c,
                    plastic));
      }
    const double bh = back_h;
    add(Prim(part("back"), "box", {0.012, w / 2 - 0.01, bh / 2},
             {-d / 2 - std::sin(recline) * bh / 2, 0, h + bh / 2 * std::cos(recline)},
             AboutY(-recline), c, plastic));
    if (rng.Bernoulli(0.5)) {  // armrests of a monobloc
      for (double sy : {-1.0, 1.0}) {
        add(Segment(partn("armrest", sy > 0 ? 0 : 1), {-d / 2, sy * (w / 2), h + 0.18},
                    {d / 2 - 0.03, sy * (w / 2), h + 0.15}, 0.018, c, plastic));
        add(Segment("", {d / 2 - 0.03, sy * (w / 2), h + 0.15}, {d / 2 - 0.03, sy * (w / 2), h},
                    0.015, c, plastic));
      }
    }
  } else if (design == "armchair") {
    const double h = internal::Param(options.params, "seat_height_m", rng.Uniform(0.38, 0.45));
    const Vector4d c = internal::PickColour(rng, kFabrics);
    const double W = rng.Uniform(0.7, 0.9), D = rng.Uniform(0.75, 0.9),
                 arm_w = rng.Uniform(0.1, 0.16);
    const double arm_h = h + rng.Uniform(0.15, 0.25), top = h + rng.Uniform(0.4, 0.55);
    add(Prim(partn("base", 0), "box", {D / 2, W / 2, (h - 0.12) / 2}, {0, 0, (h - 0.12) / 2 + 0.05},
             Quaterniond::Identity(), internal::Shade(c, 0.85), cloth));
    add(Prim(part("seat"), "box", {D / 2 - 0.08, W / 2 - arm_w, 0.06}, {0.04, 0, h - 0.06},
             Quaterniond::Identity(), c, cloth));
    add(Prim(part("back"), "box", {0.1, W / 2, (top - 0.05) / 2},
             {-D / 2 + 0.1, 0, 0.05 + (top - 0.05) / 2}, Quaterniond::Identity(), c, cloth));
    for (double sy : {-1.0, 1.0}) {
      add(Prim(partn("armrest", sy > 0 ? 0 : 1), "box", {D / 2, arm_w / 2, (arm_h - 0.05) / 2},
               {0, sy * (W / 2 - arm_w / 2), 0.05 + (arm_h - 0.05) / 2}, Quaterniond::Identity(), c,
               cloth));
    }
    const Vector4d feet = internal::PickColour(rng, kWoods);
    int k = 0;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        add(Prim(partn("leg", k++), "cylinder", {0.025, 0.025},
                 {sx * (D / 2 - 0.06), sy * (W / 2 - 0.06), 0.025}, Quaterniond::Identity(), feet,
                 wood));
  } else if (design == "folding") {
    const double h = internal::Param(options.params, "seat_height_m", seat_h_drawn - 0.02);
    const Vector4d frame = internal::PickColour(rng, kMetals);
    const Vector4d seat_c = rng.Bernoulli(0.5) ? internal::PickColour(rng, kWoods)
                                               : internal::PickColour(rng, kPlastics);
    add(Prim(part("seat"), "box", {d / 2 - 0.02, w / 2 - 0.03, 0.012}, {0, 0, h - 0.012},
             Quaterniond::Identity(), seat_c, plastic));
    const double bh = back_h * 0.8;
    for (double sy : {-1.0, 1.0}) {
      const double y = sy * (w / 2 - 0.01);
      // Front legs rise to the backrest; rear legs cross under the seat.
      add(Segment(partn("leg", sy > 0 ? 0 : 1), {d / 2, y, 0.012}, {-d / 2 + 0.03, y, h + bh},
                  0.012, frame, metal));
      add(Segment(partn("leg", sy > 0 ? 2 : 3), {-d / 2, y, 0.012}, {d / 2 - 0.05, y, h - 0.03},
                  0.012, frame, metal));
    }
    add(Prim(part("back"), "box", {0.01, w / 2 - 0.03, 0.08}, {-d / 2 + 0.05, 0, h + bh - 0.1},
             AboutY(-0.35), seat_c, plastic));
    add(Segment("", {d / 2 - 0.02, -w / 2, 0.1}, {d / 2 - 0.02, w / 2, 0.1}, 0.01, frame, metal));
  } else if (design == "stool") {
    const bool bar = rng.Bernoulli(0.4);
    const double h = internal::Param(options.params, "seat_height_m",
                                     bar ? rng.Uniform(0.62, 0.78) : seat_h_drawn);
    const double r = rng.Uniform(0.16, 0.21);
    const Vector4d top = rng.Bernoulli(0.5) ? internal::PickColour(rng, kWoods)
                                            : internal::PickColour(rng, kFabrics);
    const Vector4d legs =
        rng.Bernoulli(0.5) ? internal::PickColour(rng, kWoods) : internal::PickColour(rng, kMetals);
    add(Prim(part("seat"), "cylinder", {r, 0.025}, {0, 0, h - 0.025}, Quaterniond::Identity(), top,
             cloth));
    const int n = static_cast<int>(rng.UniformInt(3, 4));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n + 0.4;
      const double spread = r + rng.Uniform(0.0, 0.05);
      add(Segment(partn("leg", i), {0.7 * r * std::cos(a), 0.7 * r * std::sin(a), h - 0.05},
                  {spread * std::cos(a), spread * std::sin(a), 0.015}, 0.015, legs, wood));
    }
    if (bar) {  // foot ring
      add(Segment("", {-0.85 * r, -0.85 * r, h * 0.35}, {0.85 * r, 0.85 * r, h * 0.35}, 0.01, legs,
                  metal));
    }
  } else {
    throw std::invalid_argument("chair '" + id + "': unknown design '" + design + "'");
  }
  internal::GroundAndCentre(b, doc);
  return b;
}

}  // namespace mjr::scenes
