#include "sensor/sensor_registry.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/option_error.h"
#include "scenes/scenario.h"
#include "sensor/camera_sensor.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sensor/victim_sensor.h"

namespace mjr::sensor {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    const YAML::Node root = YAML::Load(yaml);
    ParseSensors(root["sensors"], "s.yaml");
  } catch (const scenes::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SensorRegistryTest, ListsEverySensorTypeOnceInMountingOrder) {
  EXPECT_EQ(SensorTypeNames(), "camera, vision, laser, victim_sensor, odometry");
  for (const SensorType& t : SensorTypes()) {
    EXPECT_EQ(FindSensorType(t.name), &t);
    EXPECT_TRUE(t.parse && t.defaults && t.mount && t.subscribe_log) << t.name;
  }
  EXPECT_EQ(FindSensorType("sonar"), nullptr);
}

TEST(SensorRegistryTest, ParsesTheSensorsSectionIntoEachTypesOptions) {
  const YAML::Node root = YAML::Load(R"(
sensors:
  laser: {noise_sigma_m: 0.02}
  victim_sensor: {range_m: 4}
  camera:
)");
  const SensorSettings s = ParseSensors(root["sensors"], "s.yaml");
  EXPECT_TRUE(s.Has("laser") && s.Has("victim_sensor") && s.Has("camera"));
  EXPECT_FALSE(s.Has("odometry"));
  EXPECT_EQ(s.Get<LaserOptions>("laser").noise_sigma_m, 0.02);
  EXPECT_EQ(s.Get<LaserOptions>("laser").fov_deg, 180);  // default
  EXPECT_EQ(s.Get<VictimSensorOptions>("victim_sensor").range_m, 4);
  EXPECT_EQ(s.Get<VictimSensorOptions>("victim_sensor").sigma, 0.05);
  EXPECT_TRUE(s.Get<CameraOptions>("camera").labels);         // a null section is the defaults
  EXPECT_EQ(s.Get<OdometryOptions>("odometry").rate_hz, 10);  // unconfigured: defaults

  scenes::RobotConfig listed;
  listed.sensors = std::vector<std::string>{"odometry", "laser"};
  EXPECT_EQ(MountedSensors(listed, s), (std::vector<std::string>{"laser", "odometry"}));
  scenes::RobotConfig all;
  EXPECT_EQ(MountedSensors(all, s), (std::vector<std::string>{"camera", "laser", "victim_sensor"}));
}

TEST(SensorRegistryTest, BadSectionsFailAtTheValueWithFileAndLine) {
  EXPECT_NE(ErrorOf("sensors: {sonar: {}}\n").find("s.yaml:1:11: sensors: unknown key 'sonar'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("sensors:\n  laser: {max_range_m: -2}\n"),
            "s.yaml:2:24: max_range_m: must be within [0.01, 1000] (value '-2')");
  EXPECT_EQ(ErrorOf("sensors:\n  odometry: {rate_hz: 0}\n"),
            "s.yaml:2:23: rate_hz: must be within [0.001, 1000] (value '0')");
  EXPECT_EQ(ErrorOf("sensors:\n  camera: {labels: maybe}\n"),
            "s.yaml:2:20: labels: expected true or false (value 'maybe')");
  EXPECT_EQ(ErrorOf("sensors:\n  victim_sensor: {sigma: 2}\n"),
            "s.yaml:2:26: sigma: must be within [0, 1] (value '2')");
  EXPECT_NE(ErrorOf("sensors:\n  laser: {range: 3}\n")
                .find("s.yaml:2:11: sensors.laser: unknown key 'range'"),
            std::string::npos);
}

TEST(SensorRegistryTest, OptionsValidateWithTheBadValueNamed) {
  LaserOptions l;
  l.step_deg = 0;
  try {
    l.Validate();
    FAIL() << "step_deg 0 accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "step_deg");
    EXPECT_STREQ(e.what(), "step_deg (0) must be within [0.01, 360]");
  }
  OdometryOptions o;
  o.yaw_sigma_deg_per_sqrt_m = -1;
  EXPECT_THROW(o.Validate(), OptionError);
  VictimSensorOptions v;
  v.name = "";
  EXPECT_THROW(v.Validate(), OptionError);
}

TEST(SensorRegistryTest, UnknownTypeInARobotListNamesItsPosition) {
  scenes::RobotConfig r;
  r.where = "s.yaml:3:5";
  r.sensors = std::vector<std::string>{"laser", "sonar"};
  r.sensor_wheres = {"s.yaml:4:15", "s.yaml:4:22"};
  try {
    CheckRobotSensors(r);
    FAIL() << "sonar accepted";
  } catch (const scenes::ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "s.yaml:4:22: unknown sensor type (known: camera, vision, laser, victim_sensor, odometry) "
                 "(value 'sonar')");
  }
}

// Every shipped scenario's sensors section parses.
TEST(SensorRegistryTest, ShippedScenariosParse) {
  int with_sensors = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MJRESCUE_SOURCE_DIR) +
                                                           "/scenes/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const scenes::Scenario s = scenes::LoadScenario(e.path());
    const SensorSettings settings = ParseSensors(s.sensors, s.file);
    for (const auto& r : scenes::ParseRobots(s.robots, s.file)) CheckRobotSensors(r);
    with_sensors += settings.Has("laser");
  }
  EXPECT_GE(with_sensors, 3);
}

}  // namespace
}  // namespace mjr::sensor
