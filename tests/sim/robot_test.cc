#include "sim/robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "tests/sim/robot_fixture.h"

namespace mjr {
namespace {

TEST(RobotModelTest, FindsElementsByConvention) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  EXPECT_GE(r.camera, 0);
  EXPECT_GE(r.laser_site, 0);
  EXPECT_GE(r.pan_qpos, 0);
  EXPECT_GE(r.tilt_qpos, 0);
  EXPECT_EQ(r.geoms.size(), 3u);  // hull, pan knob, camera knob
  EXPECT_FALSE(r.Owns(0));        // the floor
  EXPECT_THROW(RobotModel::Find(m.get(), "r2"), std::invalid_argument);
}

TEST(RobotTest, WritesPoseAndPanTiltIntoTheModel) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  auto d = MakeData(m.get());
  PathSpec path;
  path.waypoints = {{0, 0, 90.0, 0.5, 0}};
  PanTiltSchedule pt;
  pt.keys = {{0, 90, 30}};
  Robot robot(m.get(), "r1", path, pt, {1, 2, 0});
  robot.WriteTo(d.get(), false);
  mj_kinematics(m.get(), d.get());
  mj_camlight(m.get(), d.get());
  const RobotModel& rm = robot.model();
  EXPECT_NEAR(d->xpos[3 * rm.body + 0], 1, 1e-12);
  EXPECT_NEAR(d->xpos[3 * rm.body + 1], 2, 1e-12);
  // Camera looks along -z of its frame: with the base facing +x, pan 90 (left) and tilt
  // 30 (up) the optical axis is (0, cos 30, sin 30).
  const mjtNum* R = d->cam_xmat + 9 * rm.camera;
  EXPECT_NEAR(-R[2], 0, 1e-9);
  EXPECT_NEAR(-R[5], std::cos(M_PI / 6), 1e-9);
  EXPECT_NEAR(-R[8], std::sin(M_PI / 6), 1e-9);
}

}  // namespace
}  // namespace mjr
