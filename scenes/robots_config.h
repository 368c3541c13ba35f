#pragma once
// The `robots:` section of a scenario file, parsed into plain structs. (The `sensors:`
// section belongs to the sensors: sensor/sensor_registry.h reads it.)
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
//
// Errors throw scenes::ScenarioError "file:line:column: message (value 'x')".

#include <optional>
#include <string>
#include <vector>

#include "sim/path.h"

namespace YAML {
class Node;
}

namespace mjr::scenes {

/// Camera on a robot's pan-tilt mount.
struct RobotCameraConfig {
  double height_m = 0.5;  ///< camera centre above the ground, metres, in [0.3, 2]
  int width = 400;        ///< pixels
  int height = 300;       ///< pixels
  double hfov_deg = 45;   ///< horizontal field of view, degrees, in (0, 170)
};

/// One robot of a scenario.
struct RobotConfig {
  std::string name;  ///< unique, [A-Za-z0-9_]+
  PlanarPose start;  ///< start pose (yaw from heading_deg)
  RobotCameraConfig camera;
  PathSpec path;
  PanTiltSchedule pan_tilt;
  /// Sensor types mounted on this robot; none given = every sensor in `sensors:`.
  std::optional<std::vector<std::string>> sensors;
  std::vector<std::string> sensor_wheres;  ///< "file:line:column" of each entry of `sensors`
  std::string where;                       ///< "file:line:column" of the entry
};

/// Parses the `robots:` sequence (an undefined/null node gives no robots). `file` names
/// the scenario in messages. Throws ScenarioError.
std::vector<RobotConfig> ParseRobots(const YAML::Node& robots, const std::string& file);

}  // namespace mjr::scenes
