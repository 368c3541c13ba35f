#pragma once
// The `robots:` and `sensors:` sections of a scenario file, parsed into plain structs.
//
//   robots:
//     - name: r1                                  # [A-Za-z0-9_]+, unique
//       start: {x: 0, y: 0, heading_deg: 0}
//       camera: {height_m: 0.5, width: 400, height: 300, hfov_deg: 45}
//       sensors: [camera, laser, victim_sensor, odometry]   # default: every one configured
//       path:
//         loop: false
//         turn_rate_deg_s: 60
//         waypoints:
//           - {x: 4, y: 0, speed_mps: 0.5, dwell_s: 2, heading_deg: 90}
//       pan_tilt:
//         repeat_s: 8                             # optional
//         keys: [{t_s: 0, pan_deg: -30, tilt_deg: -5}, {t_s: 4, pan_deg: 30, tilt_deg: -5}]
//   sensors:                                      # each present key enables that sensor
//     camera: {rate_hz: 10, labels: true}
//     laser: {rate_hz: 10, fov_deg: 180, step_deg: 1, max_range_m: 20, noise_sigma_m: 0.01}
//     victim_sensor: {range_m: 6, phase_period_s: 0.2, hfov_deg: 40, vfov_deg: 40,
//                     step_deg: 4, mean: 0, sigma: 0.05, sedan_as_head: false}
//     odometry: {rate_hz: 10, trans_sigma_m_per_sqrt_m: 0.02,
//                yaw_sigma_deg_per_sqrt_m: 0.5, yaw_sigma_deg_per_sqrt_deg: 0.1}
//
// Errors throw scenes::ScenarioError "file:line:column: message (value 'x')".

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/path.h"

namespace mjr::scenes {

/// Camera on a robot's pan-tilt mount.
struct RobotCameraConfig {
  double height_m = 0.5;   ///< camera centre above the ground, metres, in [0.3, 2]
  int width = 400;         ///< pixels
  int height = 300;        ///< pixels
  double hfov_deg = 45;    ///< horizontal field of view, degrees, in (0, 170)
};

/// One robot of a scenario.
struct RobotConfig {
  std::string name;                 ///< unique, [A-Za-z0-9_]+
  PlanarPose start;                 ///< start pose (yaw from heading_deg)
  RobotCameraConfig camera;
  PathSpec path;
  PanTiltSchedule pan_tilt;
  /// Sensor types mounted on this robot; none given = every sensor in `sensors:`.
  std::optional<std::vector<std::string>> sensors;
  std::string where;                ///< "file:line:column" of the entry
};

/// Camera sensor: renders the robot camera (RGB, depth, ids) and labels the frame.
struct CameraSensorConfig {
  double rate_hz = 10;   ///< frames per simulated second, > 0
  bool labels = true;    ///< compute ground-truth labels of each frame (costs render passes)
  bool shadows = false;  ///< render shadows (slow on llvmpipe)
};

/// SICK-LMS-like laser scanner in the robot's horizontal plane.
struct LaserConfig {
  double rate_hz = 10;         ///< scans per simulated second, > 0
  double fov_deg = 180;        ///< angular extent, centred on the robot's heading, degrees
  double step_deg = 1;         ///< angle between beams, degrees
  double max_range_m = 20;     ///< maximum range, metres; no hit reads max_range_m
  double noise_sigma_m = 0.01; ///< Gaussian range noise (std), metres, >= 0
};

/// USARSim's VictimSensor (reference/victim_sensor.md).
struct VictimSensorConfig {
  std::string name = "VictimSensor";  ///< the {Name ...} of its messages
  double range_m = 6;          ///< ray length = maximum range, metres (USARSim default 4)
  double hfov_deg = 40;        ///< horizontal extent of the fan, degrees
  double vfov_deg = 40;        ///< vertical extent, degrees
  double step_deg = 4;         ///< ray spacing within one phase, degrees
  double phase_period_s = 0.2; ///< time between phases; 4 phases make one report
  double mean = 0;             ///< location noise mean, as a fraction of range r
  double sigma = 0.05;         ///< location noise std, as a fraction of range r
  bool sedan_as_head = false;  ///< USARSim quirk: report every car as a Head
};

/// Wheel odometry with drift that grows with distance and rotation.
struct OdometryConfig {
  double rate_hz = 10;                      ///< updates per simulated second, > 0
  double trans_sigma_m_per_sqrt_m = 0.02;   ///< position random walk: std after 1 m, metres
  double yaw_sigma_deg_per_sqrt_m = 0.5;    ///< heading drift per sqrt(metre driven), degrees
  double yaw_sigma_deg_per_sqrt_deg = 0.1;  ///< heading drift per sqrt(degree turned), degrees
};

/// Sensors configured for a scenario; unset = not mounted.
struct SensorsConfig {
  std::optional<CameraSensorConfig> camera;
  std::optional<LaserConfig> laser;
  std::optional<VictimSensorConfig> victim_sensor;
  std::optional<OdometryConfig> odometry;
};

/// The sensor type names accepted in `sensors:` and in a robot's `sensors:` list.
const std::vector<std::string>& SensorTypes();

/// Parses the `robots:` sequence (an undefined/null node gives no robots). `file` names
/// the scenario in messages. Throws ScenarioError.
std::vector<RobotConfig> ParseRobots(const YAML::Node& robots, const std::string& file);

/// Parses the `sensors:` map (undefined/null = no sensors). Throws ScenarioError.
SensorsConfig ParseSensors(const YAML::Node& sensors, const std::string& file);

/// The sensor types mounted on `robot`, in SensorTypes() order: its own list (sensors it
/// lists but `sensors:` does not configure get default settings), or every type configured.
std::vector<std::string> MountedSensors(const RobotConfig& robot, const SensorsConfig& sensors);

}  // namespace mjr::scenes
