#include "sim/path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mjr {
namespace {

constexpr double kDt = 0.02;

// Steps until finished (or max_s), returning the time each waypoint was reached and the
// pose at that moment.
struct Arrival {
  int index;
  double t;
  PlanarPose pose;
};
std::vector<Arrival> Drive(PathFollower& f, double max_s) {
  std::vector<Arrival> out;
  for (int n = 1; n * kDt <= max_s + 1e-9 && !f.finished(); ++n) {
    for (int i : f.Step(kDt)) out.push_back({i, n * kDt, f.pose()});
  }
  return out;
}

TEST(PathFollowerTest, ReachesEveryWaypointWithin5cm) {
  PathSpec spec;
  spec.turn_rate_deg_s = 90;
  spec.waypoints = {{3, 0, {}, 0.5, 0}, {3, 2, {}, 0.4, 1.0}, {0.5, 2.5, 180.0, 0.7, 0}};
  PathFollower f(spec, {});
  const auto arrivals = Drive(f, 100);
  ASSERT_EQ(arrivals.size(), 3u);
  for (const Arrival& a : arrivals) {
    const Waypoint& w = spec.waypoints[a.index];
    EXPECT_LT(std::hypot(a.pose.x_m - w.x_m, a.pose.y_m - w.y_m), 0.05) << a.index;
    EXPECT_EQ(a.index, &a - arrivals.data());
  }
  EXPECT_TRUE(f.finished());
  EXPECT_NEAR(f.pose().yaw_rad, M_PI, 1e-9);  // the last waypoint's heading
  EXPECT_NEAR(f.distance_m(), 3 + 2 + std::hypot(2.5, 0.5), 1e-9);
}

TEST(PathFollowerTest, TimingOfTurnsDrivesAndDwells) {
  // Hand-derived: drive 2 m at 0.5 m/s = 4 s (arrive at t = 4); dwell 1 s; turn 90 deg at
  // 90 deg/s = 1 s; drive 1 m at 1 m/s = 1 s (arrive at t = 7).
  PathSpec spec;
  spec.turn_rate_deg_s = 90;
  spec.waypoints = {{2, 0, {}, 0.5, 1.0}, {2, 1, {}, 1.0, 0}};
  PathFollower f(spec, {});
  const auto arrivals = Drive(f, 20);
  ASSERT_EQ(arrivals.size(), 2u);
  EXPECT_NEAR(arrivals[0].t, 4.0, kDt + 1e-9);
  EXPECT_NEAR(arrivals[1].t, 7.0, kDt + 1e-9);
  EXPECT_NEAR(f.pose().yaw_rad, M_PI / 2, 1e-9);
}

TEST(PathFollowerTest, TurnInPlaceKeepsPosition) {
  PathSpec spec;
  spec.turn_rate_deg_s = 45;
  spec.waypoints = {{1, 1, -90.0, 0.5, 0}};
  PathFollower f(spec, {1, 1, 0});
  // A quarter turn clockwise at 45 deg/s: 2 s, halfway at 1 s.
  for (int i = 0; i < 50; ++i) f.Step(kDt);
  EXPECT_NEAR(f.pose().yaw_rad, -M_PI / 4, 1e-9);
  EXPECT_EQ(f.pose().x_m, 1);
  EXPECT_EQ(f.pose().y_m, 1);
  for (int i = 0; i < 60; ++i) f.Step(kDt);
  EXPECT_TRUE(f.finished());
  EXPECT_NEAR(f.pose().yaw_rad, -M_PI / 2, 1e-9);
}

TEST(PathFollowerTest, LoopsBackToTheFirstWaypoint) {
  PathSpec spec;
  spec.loop = true;
  spec.turn_rate_deg_s = 180;
  spec.waypoints = {{1, 0, {}, 1.0, 0}, {0, 0, {}, 1.0, 0}};
  PathFollower f(spec, {});
  // One lap: 1 s + 1 s turn (180 deg) + 1 s + 1 s turn = 4 s; three laps = 6 arrivals.
  const auto arrivals = Drive(f, 12.0);
  ASSERT_GE(arrivals.size(), 6u);
  EXPECT_FALSE(f.finished());
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(arrivals[i].index, static_cast<int>(i % 2));
}

TEST(PathFollowerTest, RejectsBadSpecs) {
  PathSpec spec;
  spec.waypoints = {{1, 0, {}, 0.0, 0}};
  EXPECT_THROW(spec.Validate(), std::invalid_argument);
  spec.waypoints = {{1, 0, {}, 0.5, -1}};
  EXPECT_THROW(spec.Validate(), std::invalid_argument);
  spec.waypoints = {{1, 0, {}, 0.5, 0}};
  spec.loop = true;  // a loop over one point with no dwell takes no time
  EXPECT_THROW(spec.Validate(), std::invalid_argument);
}

TEST(PanTiltScheduleTest, InterpolatesAndRepeats) {
  PanTiltSchedule s;
  s.keys = {{0, -30, 0}, {4, 30, -10}};
  EXPECT_EQ(s.At(2).first, 0);
  EXPECT_EQ(s.At(2).second, -5);
  EXPECT_EQ(s.At(10).first, 30);  // held after the last key
  s.repeat_s = 8;                 // 4 s back from +30 to -30
  EXPECT_NEAR(s.At(6).first, 0, 1e-12);
  EXPECT_NEAR(s.At(10).first, 0, 1e-12);  // 10 = 8 + 2
  s.keys[1].t_s = 0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace mjr
