#include "sim/sim_loop.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "common/random.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "tests/sim/robot_fixture.h"
#include "tests/test_support.h"

namespace mjr {
namespace {

// A sensor that reports a noisy x position of the robot, to check rates and determinism.
class NoisyX : public Sensor {
 public:
  NoisyX(int qpos, uint64_t seed) : qpos_(qpos), rng_(Rng::Derive(seed, "noisy_x")) {}
  std::string name() const override { return "noisy_x"; }
  std::string kind() const override { return "test"; }
  std::string robot() const override { return "r1"; }
  double period_s() const override { return 0.5; }
  void Update(const mjModel*, const mjData* d, double, SensorOutputs& out) override {
    out.Publish(d->qpos[qpos_] + rng_.Normal(0, 0.1));
  }

 private:
  int qpos_;
  Rng rng_;
};

struct RunRecord {
  LoopResult result;
  std::string log;
  std::vector<std::pair<SensorStamp, double>> values;  ///< NoisyX's, from the bus
};

RunRecord RunScene(const std::string& extra, const PathSpec& path, double duration_s,
                   uint64_t seed) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(extra));
  auto d = MakeData(m.get());
  std::vector<Robot> robots;
  robots.emplace_back(m.get(), "r1", path, PanTiltSchedule{}, PlanarPose{});
  ConfigureRobotCollisions(m.get(), {&robots[0].model()});
  SimLoopOptions o;
  o.duration_s = duration_s;
  const int qpos = robots[0].model().root_qpos;
  SimLoop loop(m.get(), d.get(), std::move(robots), o);
  loop.AddSensor(std::make_unique<NoisyX>(qpos, seed));
  testing::TempDir dir;
  RunRecord run;
  loop.bus().Subscribe<double>(
      [&run](const SensorStamp& s, const double& x) { run.values.emplace_back(s, x); });
  {
    RunLog log(dir / "log.jsonl");
    run.result = loop.Run(&log);
    log.Finish();
  }
  run.log = testing::ReadFile(dir / "log.jsonl");
  return run;
}

TEST(SimLoopTest, FollowsThePathAndLogsWaypointsAtTheirPositions) {
  PathSpec path;
  path.turn_rate_deg_s = 90;
  path.waypoints = {{2, 0, {}, 1.0, 0}, {2, 2, {}, 1.0, 0}, {0, 2, 180.0, 1.0, 0}};
  const RunRecord run = RunScene("", path, 10, 1);
  // Hull bottom touches the floor plane: the floor must not stop the robot.
  EXPECT_TRUE(run.result.collisions.empty());
  ASSERT_EQ(run.result.robots.size(), 1u);
  EXPECT_EQ(run.result.robots[0].waypoints_reached, 3);
  EXPECT_TRUE(run.result.robots[0].path_finished);
  int seen = 0;
  std::istringstream in(run.log);
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["type"] != "event" || j["event"] != "waypoint") continue;
    const Waypoint& w = path.waypoints[j["index"].get<int>()];
    EXPECT_LT(std::hypot(j["x"].get<double>() - w.x_m, j["y"].get<double>() - w.y_m), 0.05);
    ++seen;
  }
  EXPECT_EQ(seen, 3);
  // 0.5 s sensor over 10 s: updates at t = 0, 0.5, ..., 10, each published with its stamp.
  EXPECT_EQ(run.result.sensor_updates.at("noisy_x"), 21);
  EXPECT_EQ(run.result.sensor_outputs.at("noisy_x"), 21);
  ASSERT_EQ(run.values.size(), 21u);
  for (size_t i = 0; i < run.values.size(); ++i) {
    EXPECT_NEAR(run.values[i].first.t_s, 0.5 * static_cast<double>(i), 1e-9);
    EXPECT_EQ(run.values[i].first.sensor, "noisy_x");
    EXPECT_EQ(run.values[i].first.kind, "test");
    EXPECT_EQ(run.values[i].first.robot, "r1");
  }
  EXPECT_EQ(run.result.steps, 500);
}

TEST(SimLoopTest, CollisionStopsTheRobotAndIsLogged) {
  // Wall face at x = 4.9; the hull reaches 0.3 m ahead of the base, so the robot must stop
  // with its base within one step (2 cm at 1 m/s) before x = 4.6.
  PathSpec path;
  path.waypoints = {{8, 0, {}, 1.0, 0}};
  const RunRecord run =
      RunScene(R"(<geom name="wall" type="box" pos="5 0 0.5" size="0.1 2 0.5"/>)", path, 8, 1);
  ASSERT_EQ(run.result.collisions.size(), 1u);
  const CollisionRecord& c = run.result.collisions[0];
  EXPECT_EQ(c.robot, "r1");
  EXPECT_EQ(c.other_geom, "wall");
  EXPECT_EQ(c.other_body, "world");
  EXPECT_NEAR(c.t_s, 4.6, 0.03);
  const RobotSummary& r = run.result.robots[0];
  EXPECT_TRUE(r.stopped);
  EXPECT_LE(r.final_pose.x_m, 4.6 + 1e-3);
  EXPECT_GT(r.final_pose.x_m, 4.57);
  EXPECT_NE(run.log.find(R"("event":"collision")"), std::string::npos);
  EXPECT_NE(run.log.find(R"("other_geom":"wall")"), std::string::npos);
  // The last pose record says stopped, at the stopping place.
  EXPECT_NE(run.log.rfind(R"("stopped":true)"), std::string::npos);
}

TEST(SimLoopTest, SameSeedGivesTheSameBytes) {
  PathSpec path;
  path.waypoints = {{3, 1, {}, 0.8, 0.5}, {0, 0, {}, 0.8, 0}};
  path.loop = true;
  const RunRecord a = RunScene("", path, 6, 42), b = RunScene("", path, 6, 42),
                  c = RunScene("", path, 6, 43);
  EXPECT_EQ(a.log, b.log);
  ASSERT_EQ(a.values.size(), c.values.size());
  bool same_values = true, other_seed_differs = false;
  for (size_t i = 0; i < a.values.size(); ++i) {
    same_values = same_values && a.values[i].second == b.values[i].second;
    other_seed_differs = other_seed_differs || a.values[i].second != c.values[i].second;
  }
  EXPECT_TRUE(same_values);
  EXPECT_TRUE(other_seed_differs);
  EXPECT_GT(a.log.size(), 1000u);
}

}  // namespace
}  // namespace mjr
