#include "scenes/robots_config.h"

#include <gtest/gtest.h>

#include "scenes/scenario.h"

#include <filesystem>

namespace mjr::scenes {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    const YAML::Node root = YAML::Load(yaml);
    ParseRobots(root["robots"], "s.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotsConfigTest, ParsesRobots) {
  const YAML::Node root = YAML::Load(R"(
robots:
  - name: r1
    start: {x: 1, y: 2, heading_deg: 90}
    camera: {height_m: 0.7, hfov_deg: 60}
    sensors: [laser, victim_sensor]
    path:
      loop: true
      turn_rate_deg_s: 45
      waypoints:
        - {x: 4, y: 2, speed_mps: 0.3, dwell_s: 2}
        - {x: 1, y: 2, heading_deg: 90}
    pan_tilt: {repeat_s: 8, keys: [{t_s: 0, pan_deg: -30}, {t_s: 4, pan_deg: 30, tilt_deg: -5}]}
)");
  const auto robots = ParseRobots(root["robots"], "s.yaml");
  ASSERT_EQ(robots.size(), 1u);
  const RobotConfig& r = robots[0];
  EXPECT_EQ(r.name, "r1");
  EXPECT_NEAR(r.start.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(r.camera.height_m, 0.7);
  EXPECT_EQ(r.camera.width, 400);  // default
  EXPECT_TRUE(r.path.loop);
  ASSERT_EQ(r.path.waypoints.size(), 2u);
  EXPECT_EQ(r.path.waypoints[0].speed_mps, 0.3);
  EXPECT_EQ(r.path.waypoints[1].speed_mps, 0.5);  // default
  EXPECT_EQ(*r.path.waypoints[1].heading_deg, 90);
  EXPECT_EQ(r.pan_tilt.keys.size(), 2u);
  EXPECT_EQ(r.where, "s.yaml:3:5");
  ASSERT_TRUE(r.sensors.has_value());
  EXPECT_EQ(*r.sensors, (std::vector<std::string>{"laser", "victim_sensor"}));
  EXPECT_EQ(r.sensor_wheres, (std::vector<std::string>{"s.yaml:6:15", "s.yaml:6:22"}));
}

TEST(RobotsConfigTest, MalformedSectionsFailWithFileAndLine) {
  // Bad speed on line 6.
  EXPECT_EQ(ErrorOf("robots:\n"
                    "  - name: r1\n"
                    "    start: {x: 0, y: 0}\n"
                    "    path:\n"
                    "      waypoints:\n"
                    "        - {x: 1, y: 0, speed_mps: fast}\n"),
            "s.yaml:6:35: speed_mps: expected a finite number (value 'fast')");
  // Unknown key in a waypoint.
  EXPECT_EQ(ErrorOf("robots:\n  - name: r1\n    start: {x: 0, y: 0}\n"
                    "    path: {waypoints: [{x: 1, y: 0, sped_mps: 1}]}\n")
                .rfind("s.yaml:4:", 0),
            0u);
  // Missing y.
  EXPECT_NE(ErrorOf("robots:\n  - name: r1\n    start: {x: 0, y: 0}\n"
                    "    path: {waypoints: [{x: 1}]}\n")
                .find("s.yaml:4:24: a waypoint needs x and y"),
            std::string::npos);
  // Duplicate names.
  EXPECT_EQ(ErrorOf("robots:\n  - {name: a, start: {x: 0, y: 0}}\n"
                    "  - {name: a, start: {x: 1, y: 0}}\n"),
            "s.yaml:3:12: duplicate robot name (value 'a')");
  // Pan/tilt keys out of order.
  EXPECT_NE(ErrorOf("robots:\n  - name: r1\n    start: {x: 0, y: 0}\n"
                    "    pan_tilt: {keys: [{t_s: 2}, {t_s: 1}]}\n")
                .find("s.yaml:4:"),
            std::string::npos);
  // Robots not a list.
  EXPECT_EQ(ErrorOf("robots: 3\n").rfind("s.yaml:1:9: robots must be a list", 0), 0u);
}

}  // namespace
}  // namespace mjr::scenes

namespace mjr::scenes {
namespace {

// Every shipped scenario's robots section parses (Cartographer's habit of testing each
// shipped configuration file; tests/sensor/sensor_registry_test.cc does the sensors).
TEST(RobotsConfigTest, ShippedScenariosParse) {
  int with_robots = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MJRESCUE_SOURCE_DIR) +
                                                           "/scenes/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(e.path());
    const auto robots = ParseRobots(s.robots, s.file);
    with_robots += !robots.empty();
  }
  EXPECT_GE(with_robots, 3);
}

}  // namespace
}  // namespace mjr::scenes
