// Ground truth: occlusion, amodal boxes, truncation, hidden objects, parts and face yaw.

#include "sim/labels.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model.h"
#include "sim/renderer.h"
#include "tests/test_support.h"

namespace mjr {
namespace {

constexpr int kW = 400, kH = 300;

struct Scene {
  MjModelPtr m;
  MjDataPtr d;
  std::unique_ptr<Renderer> r;
};

Scene Load(const std::string& xml) {
  testing::Gl();
  Scene s;
  s.m = LoadModelFromString(xml);
  s.d = MakeData(s.m.get());
  s.r = std::make_unique<Renderer>(s.m.get(), testing::NoShadows(kW, kH));
  return s;
}

// Camera at the origin looking along +x with a 60 deg vertical FOV.
CameraSpec Origin() {
  CameraSpec c;
  c.p_WC = Eigen::Vector3d::Zero();
  c.fovy_deg = 60;
  return c;
}

FrameLabels LabelScene(Scene& s, LabelOptions opt = {}) {
  Labeller lab(s.m.get(), opt);
  const Frame f = s.r->Render(s.d.get(), Origin(), kRenderAll);
  return lab.Label(s.d.get(), f, *s.r);
}

const ObjectLabel* Find(const FrameLabels& L, const std::string& name,
                        const std::optional<std::string>& part = std::nullopt) {
  for (const auto& o : L.objects) {
    if (o.name == name && o.part == part) return &o;
  }
  return nullptr;
}

// box:1 is centred on the optical axis, 6 m ahead; an unlabelled wall at x = 4 covers
// world y > 0, i.e. the image's left half, so exactly the left half of box:1's front face
// is hidden. box:2 lies wholly behind the wall; box:3 is behind the camera.
constexpr char kOcclusion[] = R"(
<mujoco>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1"/>
    <geom name="wall" type="box" pos="4 2.5 0" size="0.05 2.5 3"/>
    <body name="box:1" pos="6 0 0"><geom type="box" size="0.5 0.5 0.5"/></body>
    <body name="box:2" pos="6 2 0"><geom type="box" size="0.5 0.5 0.5"/></body>
    <body name="box:3" pos="-5 0 0"><geom type="box" size="0.5 0.5 0.5"/></body>
  </worldbody>
</mujoco>)";

TEST(LabelsTest, HalfOccludedObject) {
  Scene s = Load(kOcclusion);
  const FrameLabels L = LabelScene(s);
  const ObjectLabel* o = Find(L, "box:1");
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->visible_fraction, 0.5, 0.05);
  // Full box: the front face at x = 5.5, half width 0.5: u = 200 +- f * 0.5 / 5.5.
  const double f = 150 / std::tan(M_PI / 6);
  const double half = f * 0.5 / 5.5;
  EXPECT_NEAR(o->bbox_full.x, 200 - half, 1.0);
  EXPECT_NEAR(o->bbox_full.x + o->bbox_full.w, 200 + half, 1.0);
  EXPECT_NEAR(o->bbox_full.y, 150 - half, 1.0);
  EXPECT_NEAR(o->bbox_full.h, 2 * half, 1.0);
  // Visible box: the right half only (the wall's edge projects to the image centre).
  EXPECT_NEAR(o->bbox_visible.x, 200, 1.0);
  EXPECT_NEAR(o->bbox_visible.x + o->bbox_visible.w, 200 + half, 1.0);
  EXPECT_EQ(o->bbox_visible.y, o->bbox_full.y);
  EXPECT_EQ(o->bbox_visible.h, o->bbox_full.h);
  EXPECT_DOUBLE_EQ(o->truncation, 0.0);
  EXPECT_NEAR(o->distance_m, 6.0, 1e-6);
}

TEST(LabelsTest, FullyHiddenAndBehindCameraNotReportedByDefault) {
  Scene s = Load(kOcclusion);
  const FrameLabels L = LabelScene(s);
  EXPECT_EQ(Find(L, "box:2"), nullptr);
  EXPECT_EQ(Find(L, "box:3"), nullptr);
  EXPECT_EQ(L.objects.size(), 1u);

  LabelOptions hidden_too;
  hidden_too.include_hidden = true;
  const FrameLabels all = LabelScene(s, hidden_too);
  const ObjectLabel* hidden = Find(all, "box:2");
  ASSERT_NE(hidden, nullptr);
  EXPECT_EQ(hidden->visible_fraction, 0.0);
  EXPECT_EQ(hidden->visible_pixels, 0);
  EXPECT_GT(hidden->unoccluded_pixels, 1000);  // ~ (2 f 0.5 / 5.5)^2 = 2230 px
  const ObjectLabel* behind = Find(all, "box:3");
  ASSERT_NE(behind, nullptr);
  EXPECT_EQ(behind->visible_fraction, 0.0);
  EXPECT_EQ(behind->unoccluded_pixels, 0);
  EXPECT_DOUBLE_EQ(behind->truncation, 1.0);
  // Occluded pixels are not in the instance image.
  const int id2 = hidden->instance_id;
  EXPECT_EQ(cv::countNonZero(all.instance_ids == id2), 0);
}

TEST(LabelsTest, TruncationAtImageEdge) {
  // The box's centre projects onto the right image edge (u = 400): y = -(200 / f) * 6.
  const double f = 150 / std::tan(M_PI / 6);
  const double y = -(200 / f) * 6;
  Scene s = Load(R"(<mujoco><worldbody><light pos="0 0 5" dir="0 0 -1"/>
    <body name="box:1" pos="6 )" +
                 std::to_string(y) + R"( 0"><geom type="box" size="0.5 0.5 0.5"/></body>
    </worldbody></mujoco>)");
  const FrameLabels L = LabelScene(s);
  const ObjectLabel* o = Find(L, "box:1");
  ASSERT_NE(o, nullptr);
  // Expected: unclipped box of the 8 projected corners against the image.
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (double dx : {-0.5, 0.5})
    for (double dy : {-0.5, 0.5})
      for (double dz : {-0.5, 0.5}) {
        const double u = f * -(y + dy) / (6 + dx) + 200, v = f * -dz / (6 + dx) + 150;
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      }
  const double expected = 1 - (std::min(u1, 400.0) - u0) / (u1 - u0);
  EXPECT_NEAR(o->truncation, expected, 0.01);
  EXPECT_GT(o->truncation, 0.4);
  // The full box is clipped to the image; nothing occludes it.
  EXPECT_EQ(o->bbox_full.x + o->bbox_full.w, 400);
  EXPECT_DOUBLE_EQ(o->visible_fraction, 1.0);
}

// A victim whose head body can be turned. Its face looks along the head body's +x.
std::string Victim(double head_yaw_deg) {
  return R"(<mujoco><worldbody><light pos="0 0 5" dir="0 0 -1"/>
    <body name="victim:7" pos="4 0 -0.6">
      <geom name="victim:7/chest" type="box" pos="0 0 0" size="0.15 0.25 0.3"/>
      <geom type="box" pos="0 0 -0.5" size="0.1 0.1 0.2"/>
      <body name="head_link" pos="0 0 0.5" euler="0 0 )" +
         std::to_string(head_yaw_deg) + R"(">
        <geom name="head" type="sphere" size="0.12"/>
        <geom name="nose/head" type="box" pos="0.12 0 0" size="0.03 0.02 0.02"/>
      </body>
    </body></worldbody></mujoco>)";
}

TEST(LabelsTest, PartsAndInstanceOfVictim) {
  Scene s = Load(Victim(180));
  const FrameLabels L = LabelScene(s);
  ASSERT_NE(Find(L, "victim:7"), nullptr);
  const ObjectLabel* chest = Find(L, "victim:7", "chest");
  const ObjectLabel* head = Find(L, "victim:7", "head");
  ASSERT_NE(chest, nullptr);
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->cls, "victim");
  EXPECT_EQ(head->instance_id, Find(L, "victim:7")->instance_id);
  // Instance first, then parts by name; the unnamed geom is in the instance only.
  ASSERT_EQ(L.objects.size(), 3u);
  EXPECT_FALSE(L.objects[0].part.has_value());
  EXPECT_EQ(*L.objects[1].part, "chest");
  EXPECT_EQ(*L.objects[2].part, "head");
  // The head sphere (r 0.12 at 4 m, on the axis, 0.1 m below) is about 2 f r / 4 = 31 px.
  const double f = 150 / std::tan(M_PI / 6);
  EXPECT_NEAR(head->bbox_visible.h, 2 * f * 0.12 / std::sqrt(16 - 0.0144), 2.0);
  EXPECT_FALSE(chest->face_yaw_deg.has_value());
  // Instance box covers its parts.
  const ObjectLabel& inst = L.objects[0];
  EXPECT_LE(inst.bbox_visible.y, head->bbox_visible.y);
  EXPECT_GE(inst.bbox_visible.y + inst.bbox_visible.h,
            chest->bbox_visible.y + chest->bbox_visible.h);
}

TEST(LabelsTest, WantedFilterKeepsOnlyChosenItemsWithTheSameValues) {
  Scene s = Load(Victim(180));
  const FrameLabels all = LabelScene(s);
  LabelOptions heads;
  heads.wanted = [](const std::string& cls, const std::string* part) {
    return cls == "victim" && part && *part == "head";
  };
  const FrameLabels L = LabelScene(s, heads);
  // The head alone, though its instance is not wanted, with the unfiltered values.
  ASSERT_EQ(L.objects.size(), 1u);
  const ObjectLabel& h = L.objects[0];
  const ObjectLabel* ref = Find(all, "victim:7", "head");
  ASSERT_NE(ref, nullptr);
  EXPECT_EQ(h.part, ref->part);
  EXPECT_EQ(h.instance_id, ref->instance_id);
  EXPECT_EQ(h.visible_pixels, ref->visible_pixels);
  EXPECT_EQ(h.unoccluded_pixels, ref->unoccluded_pixels);
  EXPECT_EQ(h.bbox_full.x, ref->bbox_full.x);
  EXPECT_EQ(h.bbox_full.h, ref->bbox_full.h);
  EXPECT_EQ(h.face_yaw_deg, ref->face_yaw_deg);
  // Unwanted items still own their pixels in the instance image.
  EXPECT_EQ(cv::norm(L.instance_ids, all.instance_ids, cv::NORM_INF), 0.0);
}

TEST(LabelsTest, FaceYawConvention) {
  // Camera looks along +x from the origin, so the image's left is world +y.
  struct Case {
    double body_yaw_deg, expected_face_yaw_deg;
  };
  for (const Case c : {Case{180, 0}, Case{90, 90}, Case{-90, -90}, Case{150, 30}}) {
    Scene s = Load(Victim(c.body_yaw_deg));
    const FrameLabels L = LabelScene(s);
    const ObjectLabel* head = Find(L, "victim:7", "head");
    ASSERT_NE(head, nullptr);
    ASSERT_TRUE(head->face_yaw_deg.has_value());
    EXPECT_NEAR(*head->face_yaw_deg, c.expected_face_yaw_deg, 0.5) << "body yaw " << c.body_yaw_deg;
  }
  Scene back = Load(Victim(0));
  const FrameLabels back_labels = LabelScene(back);  // Find points into it
  const ObjectLabel* head = Find(back_labels, "victim:7", "head");
  ASSERT_NE(head, nullptr);
  EXPECT_NEAR(std::abs(*head->face_yaw_deg), 180.0, 0.5);
}

TEST(LabelsTest, PartOccludedByOwnInstance) {
  // The hand (a box right in front of the face) hides part of the head from the camera.
  Scene s = Load(R"(<mujoco><worldbody><light pos="0 0 5" dir="0 0 -1"/>
    <body name="victim:1" pos="4 0 0">
      <body name="h" euler="0 0 180"><geom name="head" type="sphere" size="0.12"/></body>
      <geom name="hand" type="box" pos="-0.3 0.06 0" size="0.02 0.06 0.2"/>
    </body></worldbody></mujoco>)");
  const FrameLabels L = LabelScene(s);
  const ObjectLabel* head = Find(L, "victim:1", "head");
  const ObjectLabel* hand = Find(L, "victim:1", "hand");
  ASSERT_NE(head, nullptr);
  ASSERT_NE(hand, nullptr);
  EXPECT_LT(head->visible_fraction, 0.85);
  EXPECT_GT(head->visible_fraction, 0.3);
  EXPECT_DOUBLE_EQ(hand->visible_fraction, 1.0);
  // The instance as a whole is not occluded by anything else.
  EXPECT_DOUBLE_EQ(Find(L, "victim:1")->visible_fraction, 1.0);
}

TEST(LabelIndexTest, NamingConvention) {
  auto m = LoadModelFromString(R"(<mujoco><worldbody>
    <body name="car:a"><geom name="car:a/wheel" size="0.1"/><geom name="body" size="0.1"/>
      <body name="x"><geom name="wheel" size="0.1"/></body>
      <body name="victim:2"><geom name="head" size="0.1"/></body>
    </body>
    <body name="plain"><geom size="0.1"/></body>
    <body name=":bad"><geom size="0.1"/></body>
  </worldbody></mujoco>)");
  const LabelIndex idx = LabelIndex::Build(m.get(), false);
  ASSERT_EQ(idx.instances().size(), 2u);
  EXPECT_EQ(idx.instances()[0].cls, "car");
  EXPECT_EQ(idx.instances()[0].id, "a");
  EXPECT_EQ(idx.instances()[0].geoms.size(), 3u);  // its own and child "x", not victim:2
  EXPECT_EQ(idx.instances()[1].name, "victim:2");
  // car:a/wheel and the child's "wheel" form one part.
  ASSERT_EQ(idx.parts().size(), 3u);
  EXPECT_EQ(idx.parts()[0].name, "wheel");
  EXPECT_EQ(idx.parts()[0].geoms.size(), 2u);
  EXPECT_EQ(idx.geom_instance(4), -1);  // "plain"

  const LabelIndex top = LabelIndex::Build(m.get(), true);
  ASSERT_EQ(top.instances().size(), 4u);
  EXPECT_EQ(top.instances()[2].cls, "body");
  EXPECT_EQ(top.instances()[2].id, "plain");
}

}  // namespace
}  // namespace mjr

namespace mjr {
namespace {

// The labeller skips isolated passes for items nothing can occlude and renders the others
// over a region only. Brute force (one full-image isolated pass per item) must agree.
TEST(LabelsTest, AmodalMasksMatchBruteForce) {
  testing::Gl();
  Simulation sim = LoadSimulation(std::string(MJRESCUE_SOURCE_DIR) + "/scenes/builtin/default.xml");
  const RendererOptions o = testing::NoShadows();
  Renderer r(sim.model.get(), o);
  Labeller lab(sim.model.get(), {});
  for (const char* cam_name : {"robot", "overview"}) {
    CameraSpec cam;
    cam.name = cam_name;
    const Frame f = r.Render(sim.data.get(), cam, kRenderAll);
    const FrameLabels L = lab.Label(sim.data.get(), f, r);
    ASSERT_GT(L.objects.size(), 10u);
    int occluded = 0;
    for (const ObjectLabel& obj : L.objects) {
      // Geoms of this item, from the index.
      std::vector<int> geoms;
      for (const auto& inst : lab.index().instances()) {
        if (inst.name != obj.name) continue;
        if (!obj.part) geoms = inst.geoms;
      }
      for (const auto& p : lab.index().parts()) {
        if (obj.part && p.name == *obj.part &&
            lab.index().instances()[p.instance].name == obj.name) {
          geoms = p.geoms;
        }
      }
      ASSERT_FALSE(geoms.empty());
      const cv::Mat ids = r.RenderIsolatedGeomIds({{geoms, cv::Rect(0, 0, o.width, o.height)}})[0];
      long count = 0;
      for (int i = 0; i < ids.rows * ids.cols; ++i) count += ids.at<int>(i) >= 0;
      EXPECT_EQ(obj.unoccluded_pixels, count)
          << cam_name << " " << obj.name << " " << obj.part.value_or("");
      occluded += obj.visible_fraction < 1.0;
    }
    EXPECT_GT(occluded, 0) << cam_name;  // the scene does exercise occlusion
  }
}

// Labels from geom ids rendered over RegionForIds() only (and only up to its depth) equal
// those from a full id image,
// for a filter that wants some classes, from the scene's cameras and free views.
TEST(LabelsTest, IdRegionGivesTheSameLabelsAsTheFullImage) {
  testing::Gl();
  Simulation sim = LoadSimulation(std::string(MJRESCUE_SOURCE_DIR) + "/scenes/builtin/default.xml");
  const RendererOptions o = testing::NoShadows();
  Renderer r(sim.model.get(), o);
  LabelOptions lo;
  lo.wanted = [](const std::string& cls, const std::string* part) {
    return cls == "chair" || (cls == "victim" && (!part || *part == "head"));
  };
  Labeller lab(sim.model.get(), lo);
  std::vector<CameraSpec> cams(2);
  cams[0].name = "robot";
  cams[1].name = "overview";
  for (double yaw : {0.0, 60.0, 150.0, -120.0}) {
    CameraSpec c;
    c.p_WC = Eigen::Vector3d(0.2, -0.3, 0.6);
    c.yaw_deg = yaw;
    c.pitch_deg = -10;
    cams.push_back(c);
  }
  int smaller = 0, labelled = 0;
  for (const CameraSpec& cam : cams) {
    const Frame full = r.Render(sim.data.get(), cam, kRenderGeomIds);
    const FrameLabels a = lab.Label(sim.data.get(), full, r);
    Frame part = r.Render(sim.data.get(), cam, 0);
    const Labeller::IdRegion region = lab.RegionForIds(sim.data.get(), part);
    const cv::Rect roi = region.roi;
    r.RenderGeomIds(&part, roi, region.max_depth_m);
    const FrameLabels b = lab.Label(sim.data.get(), part, r);
    smaller += roi.area() < o.width * o.height;
    ASSERT_EQ(a.objects.size(), b.objects.size());
    labelled += static_cast<int>(a.objects.size());
    for (size_t i = 0; i < a.objects.size(); ++i) {
      const ObjectLabel &x = a.objects[i], &y = b.objects[i];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.part, y.part);
      EXPECT_EQ(x.visible_pixels, y.visible_pixels) << x.name;
      EXPECT_EQ(x.unoccluded_pixels, y.unoccluded_pixels) << x.name;
      EXPECT_EQ(x.bbox_visible.x, y.bbox_visible.x);
      EXPECT_EQ(x.bbox_visible.w, y.bbox_visible.w);
      EXPECT_EQ(x.bbox_full.y, y.bbox_full.y);
      EXPECT_EQ(x.bbox_full.h, y.bbox_full.h);
      EXPECT_EQ(x.truncation, y.truncation);
      EXPECT_EQ(x.face_yaw_deg, y.face_yaw_deg);
    }
    // Every pixel of a wanted item lies in the region.
    for (int yy = 0; yy < full.geom_ids.rows; ++yy) {
      for (int xx = 0; xx < full.geom_ids.cols; ++xx) {
        const int g = full.geom_ids.at<int>(yy, xx);
        if (g < 0 || lab.index().geom_instance(g) < 0) continue;
        const std::string& cls = lab.index().instances()[lab.index().geom_instance(g)].cls;
        if (cls == "chair" || cls == "victim") {
          ASSERT_TRUE(roi.contains(cv::Point(xx, yy))) << xx << "," << yy;
        }
      }
    }
  }
  EXPECT_GT(labelled, 4);
  EXPECT_GT(smaller, 1);  // the region does save pixels
}

}  // namespace
}  // namespace mjr
