#pragma once
// Scenario files (YAML, see docs/scenes.md): a world and seed, extra objects at explicit
// poses, world overrides, and sections kept raw for the modules that read them (robots,
// sensors, corruptions, expectations).
//
//   world: office            # a name from ListWorlds()
//   seed: 7                  # unsigned 64-bit integer
//   world_options: {victims: 3, chairs: 6, plants: 2, clutter: 10, lighting: lamps,
//                   time_of_day_h: 9.5, layout: cellular}
//   objects:
//     - {kind: victim, variant: lying_side, id: extra1, pose: {x: 2, y: 1, z: 0, yaw_deg: 90},
//        head_yaw_deg: 20, head_pitch_deg: 0, params: {height_m: 1.7}}
//   robots: [...]            # raw (scenes/robots_config.h)
//   sensors: {...}           # raw (sensor/sensor_registry.h)
//   corruptions: [...]       # raw (stage names and parameters)
//   sim_fog: {visibility_m: 15, rgb: [185, 170, 150]}  # MuJoCo's fog in the robot
//                            # cameras' RGB images (sim/fog.h); rgb optional
//   duration_s: 60
//   expectations: {...}      # raw (run/expectations.h)
//   mapping: {...}           # raw (run/object_mapping.h: pose and range sources, the grid)
//
// Unknown keys and bad values throw ScenarioError "file:line:column: message (value 'x')".

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/world.h"
#include "sim/fog.h"

namespace mjr::scenes {

/// A malformed scenario; what() is "file:line:column: message (value 'x')".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed scenario file.
struct Scenario {
  std::string file;            ///< path it was read from
  std::string world;           ///< world template name
  std::string description;     ///< one line for people ("" = none)
  uint64_t seed = 0;           ///< world seed
  WorldOptions world_options;  ///< overrides, and `fixed` = the objects list with poses
  double duration_s = 60;      ///< simulated duration, seconds (> 0)
  YAML::Node robots, sensors, expectations;  ///< kept raw, with their marks
  YAML::Node corruptions;                    ///< kept raw (camera corruption stages)
  YAML::Node mapping;                        ///< kept raw (run/object_mapping.h)
  /// In-simulator fog (`sim_fog:`): the model's fog, drawn in the robot cameras' RGB
  /// images only; none when absent.
  std::optional<SimFogOptions> sim_fog;
  YAML::Node root;  ///< the whole document, for later sections' error marks
};

/// Reads and validates a scenario file. Throws ScenarioError.
Scenario LoadScenario(const std::filesystem::path& file);

/// Parses scenario text; `file` is used in messages only. Throws ScenarioError.
Scenario ParseScenario(const std::string& yaml_text, const std::string& file);

/// Builds the scenario's world with its extra objects. Throws ScenarioError (with the
/// object's file:line:column) when an object cannot be placed as given.
BuiltScene BuildScenario(const Scenario& scenario);

}  // namespace mjr::scenes
