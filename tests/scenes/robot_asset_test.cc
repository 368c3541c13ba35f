#include "scenes/robot_asset.h"

#include <gtest/gtest.h>

#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/robot.h"

namespace mjr::scenes {
namespace {

TEST(RobotAssetTest, P2atSizedWithCameraAtTheConfiguredHeight) {
  InstallMujocoErrorHandlers();
  RobotAssetOptions o;
  o.camera_height_m = 0.65;
  Body b = MakeRobotBody("r7", o);
  b.Place(Eigen::Vector3d(1, 2, 0), M_PI / 2);
  const Aabb box = Body(MakeRobotBody("r7", o)).Bounds();
  // Footprint 0.6 m x 0.5 m; nothing below the ground.
  EXPECT_NEAR(box.size().x(), 0.6, 1e-9);
  EXPECT_NEAR(box.size().y(), 0.5, 1e-9);
  EXPECT_NEAR(box.lo.z(), 0.0, 1e-9);
  MjcfDocument doc;
  doc.worldbody.children.push_back(b);
  auto m = LoadModelFromString(doc.ToXml());
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r7");
  ASSERT_GE(r.camera, 0);
  ASSERT_GE(r.laser_site, 0);
  // Facing +y at (1, 2): the camera centre is 0.2 m ahead, at 0.65 m, looking along +y.
  EXPECT_NEAR(d->cam_xpos[3 * r.camera + 0], 1.0, 1e-9);
  EXPECT_NEAR(d->cam_xpos[3 * r.camera + 1], 2.2, 1e-9);
  EXPECT_NEAR(d->cam_xpos[3 * r.camera + 2], 0.65, 1e-9);
  EXPECT_NEAR(-d->cam_xmat[9 * r.camera + 5], 1.0, 1e-9);  // -z column, y component
  // Only the hull collides; it starts 4 cm above the ground.
  int colliding = 0;
  for (int g : r.geoms) {
    if (m->geom_contype[g] || m->geom_conaffinity[g]) {
      ++colliding;
      EXPECT_NEAR(d->geom_xpos[3 * g + 2] - m->geom_size[3 * g + 2],
                  RobotDimensions::kGroundClearance, 1e-9);
    }
  }
  EXPECT_EQ(colliding, 1);
  o.camera_height_m = 3;
  EXPECT_THROW(MakeRobotBody("r8", o), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::scenes
