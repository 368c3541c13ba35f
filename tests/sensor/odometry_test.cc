#include "sensor/odometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "tests/sim/robot_fixture.h"

namespace mjr::sensor {
namespace {

void SetPose(const RobotModel& r, mjData* d, double x, double y, double yaw) {
  mjtNum* q = d->qpos + r.root_qpos;
  q[0] = x;
  q[1] = y;
  q[3] = std::cos(yaw / 2);
  q[6] = std::sin(yaw / 2);
}

TEST(OdometryTest, WithoutNoiseItEqualsTheTruePose) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  OdometryOptions c;
  c.trans_sigma_m_per_sqrt_m = c.yaw_sigma_deg_per_sqrt_m = c.yaw_sigma_deg_per_sqrt_deg = 0;
  Odometry odo(r, c, Rng(1));
  for (int i = 0; i <= 50; ++i) {
    const double yaw = 0.05 * i;
    SetPose(r, d.get(), 0.1 * i * std::cos(yaw), 0.1 * i * std::sin(yaw), yaw);
    const PlanarPose& p = odo.Advance(d.get());
    EXPECT_NEAR(p.x_m, 0.1 * i * std::cos(yaw), 1e-9);
    EXPECT_NEAR(p.y_m, 0.1 * i * std::sin(yaw), 1e-9);
    EXPECT_NEAR(p.yaw_rad, WrapAngle(yaw), 1e-9);
  }
}

TEST(OdometryTest, PositionDriftGrowsWithSqrtDistanceIndependentOfRate) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  OdometryOptions c;
  c.trans_sigma_m_per_sqrt_m = 0.02;
  c.yaw_sigma_deg_per_sqrt_m = c.yaw_sigma_deg_per_sqrt_deg = 0;
  // 4 m straight ahead: the along-track error has std 0.02 * sqrt(4) = 0.04 m, whether
  // taken in 10 or 80 updates.
  for (int updates : {10, 80}) {
    double sum2 = 0;
    const int runs = 600;
    for (int k = 0; k < runs; ++k) {
      Odometry odo(r, c, Rng::Derive(5, "odometry_test", k));
      for (int i = 0; i <= updates; ++i) {
        SetPose(r, d.get(), 4.0 * i / updates, 0, 0);
        odo.Advance(d.get());
      }
      const double e = odo.pose().x_m - 4.0;
      sum2 += e * e;
    }
    EXPECT_NEAR(std::sqrt(sum2 / runs), 0.04, 0.04 * 0.12) << updates;
  }
}

TEST(OdometryTest, TurningDriftsTheHeading) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  OdometryOptions c;
  c.trans_sigma_m_per_sqrt_m = c.yaw_sigma_deg_per_sqrt_m = 0;
  c.yaw_sigma_deg_per_sqrt_deg = 0.5;
  // A quarter turn in 9 steps of 10 deg: heading std 0.5 * sqrt(90) = 4.74 deg.
  double sum2 = 0;
  const int runs = 600;
  for (int k = 0; k < runs; ++k) {
    Odometry odo(r, c, Rng::Derive(6, "odometry_test", k));
    for (int i = 0; i <= 9; ++i) {
      SetPose(r, d.get(), 0, 0, i * 10 * M_PI / 180);
      odo.Advance(d.get());
    }
    const double e = (odo.pose().yaw_rad - M_PI / 2) * 180 / M_PI;
    sum2 += e * e;
    EXPECT_EQ(odo.pose().x_m, 0);  // turning in place moves nothing
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs), 0.5 * std::sqrt(90.0), 0.5 * std::sqrt(90.0) * 0.12);
}

}  // namespace
}  // namespace mjr::sensor
