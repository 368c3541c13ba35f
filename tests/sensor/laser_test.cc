#include "sensor/laser.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/robot.h"
#include "tests/sim/robot_fixture.h"

namespace mjr::sensor {
namespace {

TEST(LaserTest, WallAtKnownDistanceIsMeasuredWithin3Sigma) {
  InstallMujocoErrorHandlers();
  // Robot at the origin facing +x, laser at x = 0.25; wall face at x = 4.25: 4 m ahead,
  // 2 m to each side, so beams within atan(2/4) = 26.6 deg hit it at 4 / cos(a).
  auto m = LoadModelFromString(
      testing::RobotWorldXml(R"(<geom name="wall" type="box" pos="4.35 0 1" size="0.1 2 1"/>)"));
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  mj_kinematics(m.get(), d.get());
  LaserOptions c;
  c.noise_sigma_m = 0.01;
  LaserScanner laser(m.get(), r.laser_site, r.is_own, "r1", c, Rng(3));
  EXPECT_EQ(laser.beams(), 181);
  const LaserScan scan = laser.Scan(m.get(), d.get());
  ASSERT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_EQ(scan.angle_min_deg, -90);
  for (int i = 0; i < 181; ++i) {
    const double a = (scan.angle_min_deg + i) * M_PI / 180;
    if (std::abs(a) < 26 * M_PI / 180) {
      EXPECT_NEAR(scan.ranges_m[i], 4.0 / std::cos(a), 3 * c.noise_sigma_m) << i;
    } else if (std::abs(a) > 28 * M_PI / 180) {
      EXPECT_EQ(scan.ranges_m[i], c.max_range_m) << i;  // no return within 20 m
    }
  }
}

TEST(LaserTest, NoiseHasTheConfiguredSpread) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(
      testing::RobotWorldXml(R"(<geom name="wall" type="box" pos="3.35 0 1" size="0.1 4 1"/>)"));
  auto d = MakeData(m.get());
  const RobotModel r = RobotModel::Find(m.get(), "r1");
  mj_kinematics(m.get(), d.get());
  LaserOptions c;
  c.noise_sigma_m = 0.05;
  c.fov_deg = 0;  // a single beam straight ahead, 3 m to the wall
  LaserScanner laser(m.get(), r.laser_site, r.is_own, "r1", c, Rng(9));
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double e = laser.Scan(m.get(), d.get()).ranges_m[0] - 3.0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0, 3 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.005);
}

// The fixture robot at the origin facing +x with `extra` in the world, and the options of
// one noiseless beam straight ahead.
struct OneBeam {
  explicit OneBeam(const std::string& extra) {
    InstallMujocoErrorHandlers();
    m = LoadModelFromString(testing::RobotWorldXml(extra));
    d = MakeData(m.get());
    r = RobotModel::Find(m.get(), "r1");
    mj_kinematics(m.get(), d.get());
    options.noise_sigma_m = 0;
    options.fov_deg = 0;
  }
  MjModelPtr m;
  MjDataPtr d;
  RobotModel r;
  LaserOptions options;
};

TEST(LaserTest, OwnRobotDoesNotBlockTheBeams) {
  // The robot's own geoms never return a beam; the wall face is 2 m ahead of the laser.
  const OneBeam w(R"(<geom name="wall" type="box" pos="2.35 0 1" size="0.1 4 1"/>)");
  const auto& m = w.m;
  const auto& d = w.d;
  LaserScanner laser(m.get(), w.r.laser_site, w.r.is_own, "r1", w.options, Rng(1));
  EXPECT_NEAR(laser.Scan(m.get(), d.get()).ranges_m[0], 2.0, 1e-9);
  // Update publishes the scan on the bus, stamped with the sensor and robot.
  SensorBus bus;
  std::vector<std::pair<SensorStamp, LaserScan>> got;
  bus.Subscribe<LaserScan>(
      [&](const SensorStamp& s, const LaserScan& v) { got.emplace_back(s, v); });
  SensorOutputs out(bus, {0.1, laser.name(), laser.kind(), laser.robot()});
  laser.Update(m.get(), d.get(), 0.1, out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(out.count(), 1);
  EXPECT_EQ(got[0].first.sensor, "r1/laser");
  EXPECT_EQ(got[0].first.robot, "r1");
  EXPECT_NEAR(got[0].second.ranges_m[0], 2.0, 1e-9);
}

TEST(LaserTest, BeamsPassThroughFalseAlarmVolumes) {
  // A false-alarm volume 1 m ahead of the laser (USARSim's, for the VictimSensor only) and
  // the wall face 2 m ahead: the beam reads the wall.
  const OneBeam w(R"(<geom name="wall" type="box" pos="2.35 0 1" size="0.1 4 1"/>
         <body name="false_alarm:Head:fa" pos="1.25 0 0.32">
           <geom type="box" size="0.2 0.2 0.2" group="3" contype="0" conaffinity="0"/>
         </body>)");
  LaserScanner laser(w.m.get(), w.r.laser_site, w.r.is_own, "r1", w.options, Rng(1));
  EXPECT_NEAR(laser.Scan(w.m.get(), w.d.get()).ranges_m[0], 2.0, 1e-9);
  // With no skip list at all, the same.
  LaserScanner bare(w.m.get(), w.r.laser_site, {}, "r1", w.options, Rng(1));
  const double bare_range = bare.Scan(w.m.get(), w.d.get()).ranges_m[0];
  EXPECT_GT(bare_range, 1.5);  // not the volume at 1.05 m (the robot's hull may return)
}

}  // namespace
}  // namespace mjr::sensor
