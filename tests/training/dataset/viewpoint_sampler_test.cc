// Viewpoint sampling: targets of the class's posture only, and the cheap pre-render test
// that refuses negatives which certainly show their class.

#include "training/dataset/viewpoint_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/labels.h"
#include "sim/model.h"
#include "tests/training/dataset/training_test_scene.h"

namespace mjr::training {
namespace {

struct Room {
  MjModelPtr m = LoadModelFromString(testing::kTrainingSceneXml);
  MjDataPtr d = MakeData(m.get());
  LabelIndex index = LabelIndex::Build(m.get(), false);
  Room() { mj_kinematics(m.get(), d.get()); }
  std::vector<Target> TargetsOf(const std::string& cls) {
    return FindTargets(m.get(), d.get(), index, ClassTable()[ClassIndex(cls)]);
  }
};

TEST(ViewpointSamplerTest, FaceClassesAimOnlyAtHeadsOfTheirPosture) {
  Room r;
  // victim:1 stands, victim:2 lies down (its head body is pitched by 90 degrees).
  const auto upright = r.TargetsOf("face_frontal");
  ASSERT_EQ(upright.size(), 1u);
  EXPECT_EQ(upright[0].name, "victim:1");
  EXPECT_EQ(upright[0].part, "head");
  const auto lying = r.TargetsOf("face_lying");
  ASSERT_EQ(lying.size(), 1u);
  EXPECT_EQ(lying[0].name, "victim:2");
  EXPECT_EQ(r.TargetsOf("hand").size(), 2u);
  // Bounds from the geom boxes: the head sphere of radius 0.12 spans 0.24 m.
  EXPECT_NEAR(upright[0].size_m, 0.24, 0.01);
  EXPECT_NEAR(upright[0].min_size_m, 0.24, 0.01);
  // The chair: 0.44 m wide (rotated 30 degrees, so its box grows) and 1.02 m tall.
  const auto chair = r.TargetsOf("chair");
  ASSERT_EQ(chair.size(), 1u);
  EXPECT_NEAR(chair[0].size_m, 1.02, 0.01);
  EXPECT_NEAR(chair[0].hi_W.z() - chair[0].lo_W.z(), 1.02, 0.01);
}

TEST(ViewpointSamplerTest, ALyingFaceBinSkipsFacesToTheGroundAndAimsAtSidewaysOnes) {
  Room r;
  const auto lying = r.TargetsOf("face_lying");
  ASSERT_EQ(lying.size(), 1u);
  // victim:2's head is pitched by -90 degrees about y: its face (+x) looks straight up.
  EXPECT_NEAR(lying[0].face_z, 1.0, 1e-9);
  SceneInstance scene;
  scene.is_free = [](double, double, double) { return true; };
  DatasetConfig cfg;
  const ClassSpec& spec = ClassTable()[ClassIndex("face_lying")];
  auto views = [&](const Target& t, std::pair<double, double> bin, std::vector<double>* bearings) {
    Rng rng(5);
    int n = 0;
    for (int i = 0; i < 200; ++i) {
      const auto cam = SampleTargetView(r.m.get(), r.d.get(), scene, t, spec, bin, cfg, rng);
      if (!cam) continue;
      ++n;
      if (bearings) {
        const Eigen::Vector3d v = cam->p_WC - t.centre_W;
        bearings->push_back(std::atan2(v.y(), v.x()) * 180 / M_PI);
      }
    }
    return n;
  };
  // A face turned to the ground: never drawn with a bin, drawn without one.
  Target down = lying[0];
  down.face_z = -0.9;
  EXPECT_EQ(views(down, {-90, 90}, nullptr), 0);
  EXPECT_GT(views(down, {-180, 180}, nullptr), 0);
  // A face looking sideways (heading 0, along +x): the camera stands inside the bin.
  Target side = lying[0];
  side.face_z = 0;
  side.heading_rad = 0;
  std::vector<double> bearings;
  ASSERT_GT(views(side, {-20, 20}, &bearings), 0);
  for (double b : bearings) EXPECT_LE(std::abs(b), 20.0) << b;
  // Without a bin the bearing is anywhere.
  bearings.clear();
  views(side, {-180, 180}, &bearings);
  double widest = 0;
  for (double b : bearings) widest = std::max(widest, std::abs(b));
  EXPECT_GT(widest, 90.0);
}

TEST(ViewpointSamplerTest, NegativesThatShowTheirClassAreRefusedBeforeRendering) {
  Room r;
  DatasetConfig cfg;
  cfg.width = 200;
  cfg.height = 150;
  cfg.fovy_deg = 50;
  std::vector<int> plant;
  for (const auto& inst : r.index.instances()) {
    if (inst.cls == "plant") plant = inst.geoms;
  }
  ASSERT_EQ(plant.size(), 2u);
  // The plant stands at (1.5, -2): seen from the origin looking at it, and looking away.
  CameraSpec at;
  at.p_WC = Eigen::Vector3d(0, 0, 0.6);
  at.yaw_deg = std::atan2(-2.0, 1.5) * 180 / M_PI;
  EXPECT_TRUE(SeesAnyGeomCentre(r.m.get(), r.d.get(), at, cfg, plant));
  CameraSpec away = at;
  away.yaw_deg += 180;
  EXPECT_FALSE(SeesAnyGeomCentre(r.m.get(), r.d.get(), away, cfg, plant));
  // From behind the standing victim, low down: the rays to the pot (z 0.15) and to the
  // foliage (z 0.6) both cross the victim's legs (z 0.01-0.65 at y = 0) first.
  CameraSpec behind;
  behind.p_WC = Eigen::Vector3d(1.5, 2.0, 0.15);
  behind.yaw_deg = -90;
  behind.pitch_deg = 0;
  EXPECT_FALSE(SeesAnyGeomCentre(r.m.get(), r.d.get(), behind, cfg, plant));
  // Stepped aside by 0.5 m, the victim no longer stands in the way.
  behind.p_WC.x() = 2.0;
  EXPECT_TRUE(SeesAnyGeomCentre(r.m.get(), r.d.get(), behind, cfg, plant));
  // Behind the north wall, nothing of the room shows.
  CameraSpec outside;
  outside.p_WC = Eigen::Vector3d(1.5, 4.5, 0.6);
  outside.yaw_deg = -90;
  EXPECT_FALSE(SeesAnyGeomCentre(r.m.get(), r.d.get(), outside, cfg, plant));
}

}  // namespace
}  // namespace mjr::training
