// Renderer: exact pixels on synthetic primitives, metric depth, id images, determinism.

#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/labels.h"
#include "sim/model.h"
#include "tests/test_support.h"

namespace mjr {
namespace {

// Camera at the origin looking along +x (yaw 0, pitch 0), 60 deg vertical FOV, 400x300.
// In its OpenCV frame: x_C = -y_W, y_C = -z_W, z_C = x_W.
constexpr int kW = 400, kH = 300;
constexpr double kFovy = 60.0;

CameraSpec Origin() {
  CameraSpec c;
  c.p_WC = Eigen::Vector3d::Zero();
  c.fovy_deg = kFovy;
  return c;
}

RendererOptions TestOptions() { return testing::NoShadows(kW, kH); }

Renderer MakeRenderer(const mjModel* m) { return Renderer(m, TestOptions()); }

// A model with its data, rendered once from the origin camera.
struct Scene {
  MjModelPtr m;
  MjDataPtr d;
  std::unique_ptr<Renderer> r;
  Frame f;
};

Scene RenderScene(const char* xml, unsigned channels = kRenderAll) {
  testing::Gl();
  Scene s;
  s.m = LoadModelFromString(xml);
  s.d = MakeData(s.m.get());
  s.r = std::make_unique<Renderer>(s.m.get(), TestOptions());
  s.f = s.r->Render(s.d.get(), Origin(), channels);
  return s;
}

// A box (half sizes 0.5, 0.4, 0.3) and a sphere (r 0.4) in front of the camera, nothing
// else in view.
constexpr char kBoxAndSphere[] = R"(
<mujoco>
  <visual><headlight ambient="0.4 0.4 0.4"/></visual>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1"/>
    <body name="box:1" pos="5 1 0.2"><geom type="box" size="0.5 0.4 0.3" rgba="1 0 0 1"/></body>
    <body name="ball:1" pos="6 -1.5 -0.3"><geom type="sphere" size="0.4" rgba="0 1 0 1"/></body>
  </worldbody>
</mujoco>)";

// Exact extremes of a sphere's image along one image axis: planes through the optical
// centre containing the other image axis and tangent to the sphere, a*t^2 + b*t + c = 0
// with t = (image coordinate - principal point) / focal length.
std::pair<double, double> SphereExtent(double c_axis, double c_z, double r) {
  const double a = c_z * c_z - r * r, b = -2 * c_axis * c_z, c = c_axis * c_axis - r * r;
  const double disc = std::sqrt(b * b - 4 * a * c);
  return {(-b - disc) / (2 * a), (-b + disc) / (2 * a)};
}

TEST(RendererTest, VisibleBoxesMatchPinholeProjection) {
  Scene s = RenderScene(kBoxAndSphere, kRenderAll);
  const mjModel* m = s.m.get();
  const mjData* d = s.d.get();
  const Frame& f = s.f;
  Labeller lab(m, {});
  const FrameLabels L = lab.Label(d, f, *s.r);
  const double fy = 0.5 * kH / std::tan(kFovy / 2 * M_PI / 180), fx = fy;
  EXPECT_NEAR(f.intrinsics.fy, fy, 1e-3);
  EXPECT_NEAR(f.intrinsics.cx, 200.0, 1e-9);
  ASSERT_EQ(L.objects.size(), 2u);

  // Box: the image box of its 8 projected corners.
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (double dx : {-0.5, 0.5})
    for (double dy : {-0.4, 0.4})
      for (double dz : {-0.3, 0.3}) {
        const Eigen::Vector3d p_W(5 + dx, 1 + dy, 0.2 + dz);
        const double u = fx * -p_W.y() / p_W.x() + 200, v = fy * -p_W.z() / p_W.x() + 150;
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      }
  const ObjectLabel& box = L.objects[0];
  ASSERT_EQ(box.name, "box:1");
  EXPECT_NEAR(box.bbox_visible.x, u0, 1.0);
  EXPECT_NEAR(box.bbox_visible.x + box.bbox_visible.w, u1, 1.0);
  EXPECT_NEAR(box.bbox_visible.y, v0, 1.0);
  EXPECT_NEAR(box.bbox_visible.y + box.bbox_visible.h, v1, 1.0);
  EXPECT_DOUBLE_EQ(box.visible_fraction, 1.0);
  EXPECT_DOUBLE_EQ(box.truncation, 0.0);

  // Sphere centre in C: (1.5, 0.3, 6).
  const auto [tu0, tu1] = SphereExtent(1.5, 6, 0.4);
  const auto [tv0, tv1] = SphereExtent(0.3, 6, 0.4);
  const ObjectLabel& ball = L.objects[1];
  ASSERT_EQ(ball.name, "ball:1");
  EXPECT_NEAR(ball.bbox_visible.x, fx * tu0 + 200, 1.0);
  EXPECT_NEAR(ball.bbox_visible.x + ball.bbox_visible.w, fx * tu1 + 200, 1.0);
  EXPECT_NEAR(ball.bbox_visible.y, fy * tv0 + 150, 1.0);
  EXPECT_NEAR(ball.bbox_visible.y + ball.bbox_visible.h, fy * tv1 + 150, 1.0);
  // Distance: camera centre to the centre of the bounding volume.
  EXPECT_NEAR(ball.distance_m, std::sqrt(36 + 1.5 * 1.5 + 0.3 * 0.3), 1e-3);
  EXPECT_NEAR(box.distance_m, std::sqrt(25 + 1 + 0.04), 1e-6);
}

// A wall filling the view 4 m ahead (its face at x = 4), a box in front of it.
constexpr char kWallAndBox[] = R"(
<mujoco>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1"/>
    <body name="wall:1" pos="4.5 0 0"><geom type="box" size="0.5 20 20" rgba="0.7 0.7 0.7 1"/></body>
    <body name="box:1" pos="2.5 0.3 -0.2" euler="0 0 17">
      <geom type="box" size="0.3 0.5 0.4" rgba="0 0 1 1"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(RendererTest, PlanarDepthAtKnownDistance) {
  Scene s = RenderScene(kWallAndBox, kRenderDepth);
  const Frame& f = s.f;
  ASSERT_EQ(f.depth_m.type(), CV_32FC1);
  // Centre pixel sees the wall's face at x = 4: planar depth 4 m.
  EXPECT_NEAR(f.depth_m.at<float>(kH / 2, kW / 2 + 150), 4.0, 0.01);
  // Planar (along the axis), not range: the same at the image corner, where range is larger.
  EXPECT_NEAR(f.depth_m.at<float>(2, 2), 4.0, 0.01);
  EXPECT_NEAR(f.depth_m.at<float>(kH - 3, kW - 3), 4.0, 0.01);
}

// Expected model geom id for the ray through a pixel position: the nearest hit of the
// wall face (x = 4) or the rotated box, by slab intersection.
int ExpectedGeom(const mjModel* m, const mjData* d, double u, double v, double fx, double fy) {
  const Eigen::Vector3d dir_W(1, -(u - 200) / fx, -(v - 150) / fy);  // x_W = z_C, etc.
  const int box = 1;
  const Eigen::Vector3d c(d->geom_xpos[3 * box], d->geom_xpos[3 * box + 1],
                          d->geom_xpos[3 * box + 2]);
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->geom_xmat[9 * box + i];
  const Eigen::Vector3d o = R.transpose() * (-c), dl = R.transpose() * dir_W;
  double t0 = 0, t1 = 1e9;
  for (int a = 0; a < 3; ++a) {
    const double h = m->geom_size[3 * box + a];
    double ta = (-h - o[a]) / dl[a], tb = (h - o[a]) / dl[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
  if (t0 <= t1) return box;
  return 0;  // the wall covers the whole view
}

TEST(RendererTest, GeomIdsCorrectOnEveryPixel) {
  Scene s = RenderScene(kWallAndBox, kRenderGeomIds);
  const mjModel* m = s.m.get();
  const mjData* d = s.d.get();
  const Frame& f = s.f;
  const double fx = f.intrinsics.fx, fy = f.intrinsics.fy;
  int checked = 0, box_pixels = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      // Pixels whose centre lies within 0.02 px of an edge are ambiguous; skip them.
      const double u = x + 0.5, v = y + 0.5;
      const int e = ExpectedGeom(m, d, u, v, fx, fy);
      bool ambiguous = false;
      for (auto [du, dv] : {std::pair{0.02, 0.0}, {-0.02, 0.0}, {0.0, 0.02}, {0.0, -0.02}}) {
        ambiguous |= ExpectedGeom(m, d, u + du, v + dv, fx, fy) != e;
      }
      if (ambiguous) continue;
      ++checked;
      box_pixels += e == 1;
      ASSERT_EQ(f.geom_ids.at<int>(y, x), e) << "pixel " << x << "," << y;
    }
  }
  EXPECT_GT(checked, kW * kH * 99 / 100);
  EXPECT_GT(box_pixels, 5000);
}

TEST(RendererTest, InstanceIdsMatchGeomIds) {
  Scene s = RenderScene(kWallAndBox, kRenderAll);
  const mjModel* m = s.m.get();
  const mjData* d = s.d.get();
  const Frame& f = s.f;
  Labeller lab(m, {});
  const FrameLabels L = lab.Label(d, f, *s.r);
  ASSERT_EQ(L.instance_ids.type(), CV_16UC1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      // Geom 0 is the wall (instance 1), geom 1 the box (instance 2).
      ASSERT_EQ(L.instance_ids.at<uint16_t>(y, x), f.geom_ids.at<int>(y, x) + 1);
    }
}

TEST(RendererTest, BackgroundIsZeroAndIdsNeverBlend) {
  testing::Gl();
  // Default multisampling (offsamples 4) is on for RGB; ids must still be exact.
  auto m = LoadModelFromString(kBoxAndSphere);
  auto d = MakeData(m.get());
  Renderer r = MakeRenderer(m.get());
  const Frame f = r.Render(d.get(), Origin(), kRenderAll);
  std::set<int> ids;
  for (int i = 0; i < kW * kH; ++i) ids.insert(f.geom_ids.at<int>(i));
  EXPECT_EQ(ids, (std::set<int>{-1, 0, 1}));
  EXPECT_EQ(f.geom_ids.at<int>(0, 0), -1);
  EXPECT_EQ(f.depth_m.at<float>(0, 0), 0.0f);  // no hit
}

TEST(RendererTest, RgbTopLeftOrigin) {
  Scene s = RenderScene(kBoxAndSphere, kRenderAll);
  const Frame& f = s.f;
  // The red box is up-left of the green sphere (higher z, larger y): check colours where
  // the id image says each object is.
  const cv::Vec3b box_px = f.rgb.at<cv::Vec3b>(140, 148);
  ASSERT_EQ(f.geom_ids.at<int>(140, 148), 0);
  EXPECT_GT(box_px[0], box_px[1]);  // R > G: red box, upright image
  ASSERT_EQ(f.geom_ids.at<int>(163, 265), 1);
  const cv::Vec3b ball_px = f.rgb.at<cv::Vec3b>(163, 265);
  EXPECT_GT(ball_px[1], ball_px[0]);
}

TEST(RendererTest, SameFrameTwiceGivesIdenticalBytes) {
  testing::Gl();
  auto m = LoadModelFromString(kWallAndBox);
  auto d = MakeData(m.get());
  Renderer r = MakeRenderer(m.get());
  const Frame a = r.Render(d.get(), Origin(), kRenderAll);
  const Frame b = r.Render(d.get(), Origin(), kRenderAll);
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.depth_m, b.depth_m, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.geom_ids, b.geom_ids, cv::NORM_INF), 0.0);
  // A second renderer in the same process too.
  Renderer r2 = MakeRenderer(m.get());
  const Frame c = r2.Render(d.get(), Origin(), kRenderAll);
  EXPECT_EQ(cv::norm(a.rgb, c.rgb, cv::NORM_INF), 0.0);
}

TEST(RendererTest, NamedCameraAndErrors) {
  testing::Gl();
  auto m = LoadModelFromString(R"(
<mujoco><worldbody>
  <camera name="front" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="50"/>
  <geom type="box" pos="5 0 0" size="0.5 0.5 0.5"/>
</worldbody></mujoco>)");
  auto d = MakeData(m.get());
  Renderer r = MakeRenderer(m.get());
  CameraSpec named;
  named.name = "front";
  const Frame f = r.Render(d.get(), named, kRenderDepth);
  EXPECT_NEAR(f.intrinsics.fovy_deg, 50.0, 1e-4);
  // Looks along +x like the free camera: the box face is 4.5 m away at the centre.
  EXPECT_NEAR(f.depth_m.at<float>(kH / 2, kW / 2), 4.5, 0.01);
  EXPECT_NEAR(f.X_WC.translation().norm(), 0.0, 1e-6);
  EXPECT_NEAR((f.X_WC.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-6);

  CameraSpec unknown;
  unknown.name = "nope";
  try {
    r.Render(d.get(), unknown);
    FAIL() << "unknown camera accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown camera 'nope'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("front"), std::string::npos);
  }
  CameraSpec bad_fov = Origin();
  bad_fov.fovy_deg = 0;
  EXPECT_THROW(r.Render(d.get(), bad_fov), std::invalid_argument);
  RendererOptions zero;
  zero.width = 0;
  EXPECT_THROW(zero.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace mjr

namespace mjr {
namespace {

TEST(RendererTest, GeomIdsOverARegionEqualTheFullPassThere) {
  testing::Gl();
  auto m = LoadModelFromString(kBoxAndSphere);
  auto d = MakeData(m.get());
  Renderer r = MakeRenderer(m.get());
  const Frame full = r.Render(d.get(), Origin(), kRenderGeomIds);
  Frame part = r.Render(d.get(), Origin(), 0);
  EXPECT_TRUE(part.geom_ids.empty());
  EXPECT_TRUE(part.X_WC.isApprox(full.X_WC));
  const cv::Rect roi(120, 60, 150, 130);
  r.RenderGeomIds(&part, roi);
  EXPECT_EQ(cv::norm(part.geom_ids(roi), full.geom_ids(roi), cv::NORM_INF), 0.0);
  // Depths agree to the depth buffer's resolution (the narrowed frustum's projection
  // rounds differently): 24 bits over these 5-6 m are below 1 mm.
  EXPECT_LT(cv::norm(part.id_depth_m(roi), full.id_depth_m(roi), cv::NORM_INF), 1e-3);
  cv::Mat outside = part.geom_ids.clone();
  outside(roi).setTo(-1);
  EXPECT_EQ(cv::countNonZero(outside != -1), 0);
  EXPECT_GT(cv::countNonZero(part.geom_ids(roi) >= 0), 1000);  // the box is in the region
  r.RenderGeomIds(&part, cv::Rect());
  EXPECT_EQ(cv::countNonZero(part.geom_ids != -1), 0);
}

TEST(RendererTest, RegionPassEqualsCropOfFullPass) {
  testing::Gl();
  auto m = LoadModelFromString(kBoxAndSphere);
  auto d = MakeData(m.get());
  Renderer r = MakeRenderer(m.get());
  r.Render(d.get(), Origin(), kRenderGeomIds);
  const cv::Rect roi(131, 97, 173, 88);
  const auto out = r.RenderIsolatedGeomIds({{{0, 1}, cv::Rect(0, 0, kW, kH)}, {{0, 1}, roi}});
  ASSERT_EQ(out[1].size(), roi.size());
  EXPECT_EQ(cv::norm(out[0](roi), out[1], cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(out[1] >= 0), 1000);
  // Only the requested geoms are drawn.
  const auto only_ball = r.RenderIsolatedGeomIds({{{1}, cv::Rect(0, 0, kW, kH)}})[0];
  EXPECT_EQ(cv::countNonZero(only_ball == 0), 0);
  EXPECT_THROW(r.RenderIsolatedGeomIds({{{1}, cv::Rect(390, 0, 20, 10)}}), std::invalid_argument);
}

// The exact shortcuts (culling, coarse plane grids and no textures in id passes) must
// never change a pixel: textured and plain geoms of every kind around the camera, many
// whose centres lie outside the view while part of them shows (long capsules, an
// off-centre mesh, big boxes straddling the edges), from several directions.
TEST(RendererTest, FrustumCullingChangesNoPixel) {
  testing::Gl();
  std::string xml = R"(<mujoco><visual><headlight ambient="0.5 0.5 0.5"/></visual>
    <asset><mesh name="wedge" vertex="1 1 0  1.4 1 0  1 1.4 0  1 1 0.4"/>
      <texture name="check" type="2d" builtin="checker" width="64" height="64" rgb1="1 0 0" rgb2="0 1 0"/>
      <material name="checked" texture="check" texrepeat="4 4"/></asset><worldbody>
    <light pos="0 0 5" dir="0 0 -1"/><geom type="plane" size="10 10 0.1" pos="0 0 -1" rgba=".5 .5 .5 1"/>)";
  const char* types[] = {"box", "sphere", "capsule", "cylinder", "ellipsoid"};
  for (int i = 0; i < 40; ++i) {
    const double a = i * 9.0 * M_PI / 180.0, r = 2.0 + 0.1 * (i % 5);
    const std::string type = types[i % 5];
    const std::string size = type == "capsule" ? "0.05 1.5"
                             : type == "box"   ? "0.6 0.1 0.3"
                                               : "0.2 0.3 0.25";
    xml += "<geom type=\"" + type + "\" size=\"" + size + "\" pos=\"" +
           std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " " +
           std::to_string(0.2 * (i % 3) - 0.2) + "\" euler=\"" + std::to_string(17 * i) + " 90 " +
           std::to_string(31 * i) + "\" rgba=\"" + std::to_string((i % 7) / 7.0) + " 0.4 " +
           std::to_string((i % 3) / 3.0) + " 1\"" + (i % 4 == 0 ? " material=\"checked\"" : "") +
           "/>";
  }
  xml +=
      R"(<geom type="mesh" mesh="wedge" pos="0.5 -1.2 -0.2" rgba="0 0 1 1"/></worldbody></mujoco>)";
  auto m = LoadModelFromString(xml);
  auto d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  RendererOptions on = TestOptions(), off = TestOptions();
  off.exact_shortcuts = false;
  Renderer culled(m.get(), on), full(m.get(), off);
  for (double yaw : {0.0, 37.0, 90.0, 181.0, -66.0}) {
    CameraSpec c = Origin();
    c.yaw_deg = yaw;
    c.pitch_deg = yaw < 0 ? -25 : 5;
    const Frame a = culled.Render(d.get(), c, kRenderAll);
    const Frame b = full.Render(d.get(), c, kRenderAll);
    EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0) << "yaw " << yaw;
    EXPECT_EQ(cv::norm(a.depth_m, b.depth_m, cv::NORM_INF), 0.0) << "yaw " << yaw;
    EXPECT_EQ(cv::norm(a.geom_ids, b.geom_ids, cv::NORM_INF), 0.0) << "yaw " << yaw;
    // Region passes too (their frustum is narrower, so they cull more).
    std::vector<int> all(m->ngeom);
    for (int g = 0; g < m->ngeom; ++g) all[g] = g;
    const cv::Rect roi(0, 140, 90, 160);
    EXPECT_EQ(cv::norm(culled.RenderIsolatedGeomIds({{all, roi}})[0],
                       full.RenderIsolatedGeomIds({{all, roi}})[0], cv::NORM_INF),
              0.0)
        << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace mjr
