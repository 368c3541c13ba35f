#include "run/map_recorder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/random.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/sim_loop.h"
#include "tests/sim/robot_fixture.h"

namespace mjr::run {
namespace {

using ::testing::HasSubstr;

// A walled box whose inner faces run through the middle of the 0.1 m cells +-30:
// x = 3.05 (cell 30) and -2.95 (cell -30), y likewise.
const char* kBox = R"(
    <geom name="east" type="box" pos="3.15 0.05 0.5" size="0.1 3.2 0.5"/>
    <geom name="west" type="box" pos="-3.05 0.05 0.5" size="0.1 3.2 0.5"/>
    <geom name="north" type="box" pos="0.05 3.15 0.5" size="3.2 0.1 0.5"/>
    <geom name="south" type="box" pos="0.05 -3.05 0.5" size="3.2 0.1 0.5"/>)";

struct BoxRun {
  std::vector<std::pair<double, PlanarPose>> odometry;  // every reading: t, pose
  std::vector<PlanarPose> true_at_reading;              // the true base at each reading
  std::vector<PlanarPose> true_at_scan;                 // the true base at each scan
  long scans = 0;
};

// Runs r1 (the fixture robot, laser 0.25 m ahead of the base) in the box from `start`
// along `path` for `duration_s`, with a noiseless 360-degree laser at 0.5-degree steps and
// odometry (both 10 Hz), the recorder subscribed. `check` sees the recorder at the end.
template <typename Check>
BoxRun RunInBox(const PlanarPose& start, const PathSpec& path, double duration_s,
             const MapRecorderOptions& options, const sensor::OdometryOptions& odometry,
             Check check) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(kBox));
  auto d = MakeData(m.get());
  std::vector<Robot> robots;
  robots.emplace_back(m.get(), "r1", path, PanTiltSchedule{}, start);
  ConfigureRobotCollisions(m.get(), {&robots[0].model()});
  const RobotModel rm = robots[0].model();
  std::vector<scenes::RobotConfig> configs(1);
  configs[0].name = "r1";
  configs[0].start = start;
  SimLoopOptions lo;
  lo.duration_s = duration_s;
  SimLoop loop(m.get(), d.get(), std::move(robots), lo);
  sensor::LaserOptions laser;
  laser.fov_deg = 360;
  laser.step_deg = 0.5;
  laser.noise_sigma_m = 0;
  loop.AddSensor(std::make_unique<sensor::LaserScanner>(m.get(), rm.laser_site, rm.is_own, "r1",
                                                        laser, Rng(1)));
  loop.AddSensor(std::make_unique<sensor::Odometry>(rm, odometry, Rng(2)));
  BoxRun run;
  MapRecorder recorder(loop.bus(), m.get(), d.get(), configs, loop.robots(), options);
  const std::vector<Robot>& running = loop.robots();
  loop.bus().Subscribe<sensor::OdometryReading>(
      [&run, &running](const SensorStamp& s, const sensor::OdometryReading& r) {
        run.odometry.emplace_back(s.t_s, r.pose);
        run.true_at_reading.push_back(running[0].state().base);
      });
  loop.bus().Subscribe<sensor::LaserScan>(
      [&run, &running](const SensorStamp&, const sensor::LaserScan&) {
        ++run.scans;
        run.true_at_scan.push_back(running[0].state().base);
      });
  loop.Run(nullptr);
  check(recorder);
  return run;
}

sensor::OdometryOptions Noiseless() {
  sensor::OdometryOptions o;
  o.trans_sigma_m_per_sqrt_m = 0;
  o.yaw_sigma_deg_per_sqrt_m = 0;
  o.yaw_sigma_deg_per_sqrt_deg = 0;
  return o;
}

// The wall ring (cells with |i| or |j| = 30) is occupied, the inside free, the outside
// unknown.
void ExpectTheBox(const mapping::OccupancyGrid& grid) {
  using mapping::CellState;
  for (int k = -30; k <= 30; ++k) {
    for (const Eigen::Vector2i& c : {Eigen::Vector2i(30, k), Eigen::Vector2i(-30, k),
                                    Eigen::Vector2i(k, 30), Eigen::Vector2i(k, -30)}) {
      EXPECT_EQ(grid.CellStateOf(c), CellState::kOccupied) << c.transpose();
    }
  }
  for (const Eigen::Vector2i& c : {Eigen::Vector2i(0, 0), Eigen::Vector2i(10, 10),
                                  Eigen::Vector2i(-20, 15), Eigen::Vector2i(29, 0),
                                  Eigen::Vector2i(-29, -29), Eigen::Vector2i(0, 29)}) {
    EXPECT_EQ(grid.CellStateOf(c), CellState::kFree) << c.transpose();
  }
  for (const Eigen::Vector2i& c : {Eigen::Vector2i(31, 0), Eigen::Vector2i(0, -31),
                                  Eigen::Vector2i(35, 35), Eigen::Vector2i(-40, 3)}) {
    EXPECT_EQ(grid.CellStateOf(c), CellState::kUnknown) << c.transpose();
  }
  EXPECT_EQ(grid.observed_bounds().min, Eigen::Vector2i(-30, -30));
  EXPECT_EQ(grid.observed_bounds().max, Eigen::Vector2i(30, 30));
}

TEST(MapRecorderTest, TruePosesPutTheWallsInTheirCells) {
  // Standing at the origin facing +y: the laser is at (0, 0.25), 1 s of scans at 10 Hz.
  const PlanarPose start{0, 0, M_PI / 2};
  RunInBox(start, PathSpec{}, 1.0, MapRecorderOptions{}, Noiseless(),
           [](const MapRecorder& r) {
             ExpectTheBox(r.grid());
             EXPECT_EQ(r.scans_inserted(), 11);  // t = 0, 0.1, ..., 1.0
             EXPECT_EQ(r.scans_skipped(), 0);
             // A robot standing still has a one-point path at its base.
             ASSERT_EQ(r.paths().count("r1"), 1u);
             ASSERT_EQ(r.paths().at("r1").size(), 1u);
             EXPECT_TRUE(r.paths().at("r1")[0].isZero(1e-12));
           });
}

TEST(MapRecorderTest, NoiselessOdometryGivesTheSameWallsThroughTheLaserOffset) {
  // The odometry pose is the base's; the 0.25 m offset to the laser, turned by the
  // heading, must be composed onto it or the walls would land 2-3 cells off.
  MapRecorderOptions o;
  o.pose = PoseSource::kOdometry;
  const PlanarPose start{0, 0, M_PI / 2};
  RunInBox(start, PathSpec{}, 1.0, o, Noiseless(), [](const MapRecorder& r) {
    ExpectTheBox(r.grid());
    // The scan at t = 0 comes before the first reading: odometry's error is still zero.
    EXPECT_EQ(r.scans_skipped(), 0);
    EXPECT_EQ(r.scans_inserted(), 11);
  });
}

TEST(MapRecorderTest, DrivingWithTruePosesKeepsTheWallsAndTracesThePath) {
  PathSpec path;
  path.waypoints = {{1.0, 0.0, {}, 0.5, 0}};
  RunInBox(PlanarPose{}, path, 2.5, MapRecorderOptions{}, Noiseless(),
           [](const MapRecorder& r) {
             ExpectTheBox(r.grid());
             const std::vector<Eigen::Vector2d>& p = r.paths().at("r1");
             // 0.05 m per scan from x = 0 to 1 at 0.5 m/s, then standing: 21 points.
             ASSERT_EQ(p.size(), 21u);
             for (size_t k = 0; k < p.size(); ++k) {
               EXPECT_NEAR(p[k].x(), 0.05 * k, 1e-9) << k;
               EXPECT_NEAR(p[k].y(), 0.0, 1e-9) << k;
             }
           });
}

TEST(MapRecorderTest, OdometryPathCarriesTheErrorOfTheLatestReading) {
  // Strong drift, so that odometry and truth part visibly.
  sensor::OdometryOptions drift;
  drift.trans_sigma_m_per_sqrt_m = 0.2;
  drift.yaw_sigma_deg_per_sqrt_m = 5;
  PathSpec path;
  path.waypoints = {{1.0, 0.0, {}, 0.5, 0}};
  MapRecorderOptions o;
  o.pose = PoseSource::kOdometry;
  std::vector<Eigen::Vector2d> got;
  long inserted = 0;
  const BoxRun run = RunInBox(PlanarPose{}, path, 1.5, o, drift, [&](const MapRecorder& r) {
    got = r.paths().at("r1");
    inserted = r.scans_inserted();
  });
  // Laser and odometry both at 10 Hz; the laser updates first in a tick, so scan k sees the
  // error of reading k - 1, E = X_odom · X_true⁻¹ then, applied to the true base at the scan
  // (scan 0: no reading yet, no error).
  ASSERT_EQ(run.odometry.size(), 16u);
  ASSERT_EQ(run.true_at_scan.size(), 16u);
  EXPECT_EQ(run.scans, 16);
  EXPECT_EQ(inserted, 16);
  ASSERT_EQ(got.size(), 16u);
  double off_truth = 0;
  for (size_t k = 0; k < got.size(); ++k) {
    Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
    if (k > 0) {
      E = PlanarTransform(run.odometry[k - 1].second) *
          PlanarTransform(run.true_at_reading[k - 1]).inverse();
    }
    const Eigen::Vector3d want = E * PlanarTransform(run.true_at_scan[k]).translation();
    EXPECT_NEAR(got[k].x(), want.x(), 1e-9) << k;
    EXPECT_NEAR(got[k].y(), want.y(), 1e-9) << k;
    off_truth = std::max(off_truth, std::abs(got[k].y()));
  }
  EXPECT_GT(off_truth, 1e-3);  // the truth has y = 0 throughout
}

TEST(MapRecorderTest, MapPngIsDeterministicAndEstimatesComeFromTheResult) {
  std::string a, b;
  const auto draw = [](std::string* out) {
    return [out](const MapRecorder& r) {
      const std::vector<mapping::TrueObject> truth = {
          {"victim:1", "face_frontal", {1.0, 2.0}, {}}, {"chair:1", "chair", {-2.0, 1.0}, {}}};
      // objects.json's layout (ObjectMapping::Result): the vision track 2 found victim:1.
      const nlohmann::ordered_json result = {
          {"vision",
           {{"objects",
             {{{"name", "victim:1"}, {"found", true}, {"track", 2}},
              {{"name", "chair:1"}, {"found", false}}}},
            {"tracks",
             {{{"id", 1}, {"family", "chair"}, {"confirmed", false}, {"p_W", {0.5, -1.0}}},
              {{"id", 2}, {"family", "face_frontal"}, {"confirmed", true}, {"p_W", {1.2, 1.7}}}}}}}};
      const auto objects = MapRecorder::TruthOf(truth);
      const auto estimates = MapRecorder::EstimatesOf(result, objects);
      ASSERT_EQ(estimates.size(), 2u);
      EXPECT_EQ(estimates[0].sensor, "vision");
      EXPECT_EQ(estimates[0].truth, -1);
      EXPECT_FALSE(estimates[0].confirmed);
      EXPECT_EQ(estimates[1].family, "face_frontal");
      EXPECT_EQ(estimates[1].truth, 0);
      EXPECT_EQ(estimates[1].p_W, Eigen::Vector2d(1.2, 1.7));
      ASSERT_EQ(objects.size(), 2u);
      EXPECT_EQ(objects[1].name, "chair:1");
      *out = r.MapPng(estimates, objects);
    };
  };
  RunInBox(PlanarPose{}, PathSpec{}, 0.3, MapRecorderOptions{}, Noiseless(), draw(&a));
  RunInBox(PlanarPose{}, PathSpec{}, 0.3, MapRecorderOptions{}, Noiseless(), draw(&b));
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, b);
}

TEST(MapRecorderTest, RejectsMismatchedRobotsAndBadOptions) {
  InstallMujocoErrorHandlers();
  auto m = LoadModelFromString(testing::RobotWorldXml(""));
  auto d = MakeData(m.get());
  std::vector<Robot> robots;
  robots.emplace_back(m.get(), "r1", PathSpec{}, PanTiltSchedule{}, PlanarPose{});
  SensorBus bus;
  std::vector<scenes::RobotConfig> configs(1);
  configs[0].name = "r2";
  try {
    MapRecorder r(bus, m.get(), d.get(), configs, robots);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'r1' but its config names 'r2'"));
  }
  configs[0].name = "r1";
  MapRecorderOptions o;
  o.grid.cell_m = 5;
  try {
    MapRecorder r(bus, m.get(), d.get(), configs, robots, o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("cell_m (5)"));
  }
  o = {};
  o.image.px_per_cell = 64;
  EXPECT_THROW(MapRecorder(bus, m.get(), d.get(), configs, robots, o), std::invalid_argument);
  EXPECT_NO_THROW(MapRecorder(bus, m.get(), d.get(), configs, robots));
}

}  // namespace
}  // namespace mjr::run
