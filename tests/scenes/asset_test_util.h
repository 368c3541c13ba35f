#pragma once
// Helpers for the asset tests: a lit stage, writing and loading a document, rendering one
// asset from in front and finding labels.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "scenes/mjcf.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "tests/test_support.h"

namespace mjr::scenes::testing {

/// A document with a floor and two lights.
inline MjcfDocument Stage() {
  MjcfDocument doc;
  doc.extent = 10;
  Geom floor;
  floor.name = "floor";
  floor.type = "plane";
  floor.size = {60, 60, 0.1};
  floor.rgba = Eigen::Vector4d(0.45, 0.45, 0.45, 1);
  doc.worldbody.geoms.push_back(floor);
  Light key;
  key.pos = {-3, 2, 5};
  key.dir = Eigen::Vector3d(0.5, -0.3, -1).normalized();
  key.diffuse = {0.7, 0.7, 0.7};
  key.directional = true;
  doc.worldbody.lights.push_back(key);
  Light fill = key;
  fill.dir = Eigen::Vector3d(-0.3, 0.5, -1).normalized();
  fill.diffuse = {0.3, 0.3, 0.3};
  doc.worldbody.lights.push_back(fill);
  return doc;
}

/// A loaded model with a renderer (no shadows).
struct Loaded {
  MjModelPtr m;
  MjDataPtr d;
  std::unique_ptr<Renderer> r;
  std::unique_ptr<Labeller> lab;
};

/// Writes `doc` into `dir` and loads dir/scene.xml from disk, as MuJoCo's tools would.
inline Loaded WriteAndLoad(const MjcfDocument& doc, const std::filesystem::path& dir) {
  mjr::testing::Gl();
  doc.Write(dir);
  Loaded s;
  s.m = LoadModelFromFile(dir / "scene.xml");
  s.d = MakeData(s.m.get());
  RendererOptions o = mjr::testing::NoShadows();
  o.reflections = false;
  s.r = std::make_unique<Renderer>(s.m.get(), o);
  s.lab = std::make_unique<Labeller>(s.m.get(), LabelOptions{});
  return s;
}

/// Camera looking along +x at a point, from `distance_m` behind it at height `height_m`.
inline CameraSpec LookAlongX(const Eigen::Vector3d& target, double distance_m, double height_m,
                             double fovy_deg = 50) {
  CameraSpec c;
  c.p_WC = Eigen::Vector3d(target.x() - distance_m, target.y(), height_m);
  c.yaw_deg = 0;
  c.pitch_deg = std::atan2(target.z() - height_m, distance_m) * 180 / M_PI;
  c.fovy_deg = fovy_deg;
  return c;
}

inline FrameLabels RenderAndLabel(Loaded& s, const CameraSpec& cam, Frame* frame_out = nullptr) {
  Frame f = s.r->Render(s.d.get(), cam, kRenderAll);
  FrameLabels L = s.lab->Label(s.d.get(), f, *s.r);
  if (frame_out) *frame_out = std::move(f);
  return L;
}

inline const ObjectLabel* FindLabel(const FrameLabels& L, const std::string& name,
                                    const std::optional<std::string>& part = std::nullopt) {
  for (const auto& o : L.objects) {
    if (o.name == name && o.part == part) return &o;
  }
  return nullptr;
}

}  // namespace mjr::scenes::testing
