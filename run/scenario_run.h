#pragma once
// The run layer: one scenario run from file to outputs. It reads the scenario once, builds
// the scene with the robots' bodies, loads it into MuJoCo, mounts every robot's sensors from
// the registry (sensor/sensor_registry.h) into a SimLoop, and subscribes its consumers to
// the sensors' typed values: the run log (JSON only there) today; mapping and scoring attach
// to bus() the same way. DIR/log.jsonl is written as the run goes, DIR/summary.json at the
// end, with DIR/map.png when a laser is mounted. `mjrescue run` and bench/run_bench call
// RunScenarioFile().

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/expectations.h"
#include "run/map_recorder.h"
#include "run/object_mapping.h"
#include "scenes/mjcf.h"
#include "scenes/robots_config.h"
#include "scenes/scenario.h"
#include "sensor/sensor_registry.h"
#include "sim/fog.h"
#include "sim/model.h"
#include "sim/run_log.h"
#include "sim/sim_loop.h"

namespace mjr::run {

/// What the scenario says about a run.
struct RunSetup {
  std::string scenario_file;  ///< for the log header and messages
  std::string world;          ///< world name, for the log header
  uint64_t seed = 0;          ///< run seed (sensor noise streams derive from it)
  double duration_s = 60;     ///< simulated seconds
  std::vector<scenes::RobotConfig> robots;
  sensor::SensorSettings sensors;
  sensor::CorruptionPipeline corruptions;  ///< the scenario's `corruptions:` (camera images)
  /// The scenario's `sim_fog:`: set on the model, drawn in the robot cameras' RGB images.
  std::optional<SimFogOptions> sim_fog;
  MappingOptions mapping;     ///< the scenario's `mapping:` section
  std::string mapping_where;  ///< "file:line:column" of that section, for messages
  std::string description;    ///< the scenario's description, for the report
  Expectations expectations;  ///< checked when the run ends (not when interrupted)
};

/// How to run it.
struct RunOptions {
  bool render = true;                ///< false: camera sensors are not mounted (--no-render)
  double time_step_s = 0.02;         ///< loop time step, seconds
  int save_every = 0;                ///< save every Nth camera frame (0 = none)
  std::filesystem::path frames_dir;  ///< where: frames_dir/<robot>/<frame>/ (if save_every)
};

/// Result of Run(), with the wall-clock figures that only the summary carries.
struct RunOutcome {
  LoopResult loop;
  double wall_s = 0;
  double real_time_factor = 0;  ///< simulated seconds per wall second
  size_t log_lines = 0;
  nlohmann::ordered_json summary;
  /// The expectations checked (empty when the scenario has none or the run was interrupted).
  std::vector<ExpectationResult> expectations;
};

/// A prepared run: model loaded, robots and sensors built. Construction validates
/// everything and touches no output; a camera sensor needs a current OpenGL context
/// (EglContext) from construction to destruction. Non-copyable.
class ScenarioRun {
 public:
  /// Throws std::invalid_argument / ModelLoadError / MujocoError / ScenarioError on bad input.
  ScenarioRun(scenes::MjcfDocument doc, RunSetup setup, RunOptions options);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// The bus the mounted sensors publish on: subscribe consumers (mapping, scoring) before
  /// Run(). The run log is subscribed already.
  SensorBus& bus() { return loop_->bus(); }

  /// Runs to the end (or until *stop), writing out_dir/log.jsonl as it goes and
  /// out_dir/summary.json, the scored outputs and the report (report.html, report.md,
  /// run/report.h) at the end; checks the expectations unless interrupted. `progress(t_sim_s)` is called after each step.
  /// Call once.
  RunOutcome Run(const std::filesystem::path& out_dir, const std::atomic<bool>* stop = nullptr,
                 const std::function<void(double)>& progress = {});

  const mjModel* model() const { return model_.get(); }
  const RunSetup& setup() const { return setup_; }

 private:
  RunSetup setup_;
  RunOptions options_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::unique_ptr<SimLoop> loop_;
  RunLog* log_ = nullptr;  // the log Run() writes, for the sensor-record subscriber
  std::unique_ptr<ObjectMapping> mapping_;  // when a vision or VictimSensor is mounted
  std::unique_ptr<MapRecorder> map_;        // when a laser is mounted
};

/// Adds each robot's body (scenes/robot_asset.h) to `doc` at its start pose.
void AddRobots(scenes::MjcfDocument& doc, const std::vector<scenes::RobotConfig>& robots);

/// A scenario file run as `mjrescue run` runs it.
struct RunRequest {
  std::filesystem::path scenario;     ///< scenario YAML
  std::filesystem::path out;          ///< output folder (log.jsonl, summary.json, frames/)
  bool render = true;                 ///< false: no cameras (and no EGL context)
  double time_step_s = 0.02;          ///< loop time step, seconds
  std::optional<double> duration_s;   ///< simulated seconds (default: the scenario's)
  int save_every = 0;                 ///< save every Nth camera frame under out/frames/
  std::optional<bool> camera_labels;  ///< overrides the scenario's sensors.camera.labels
  /// A corruption pipeline file that replaces the scenario's `corruptions:` ("" = keep it).
  std::filesystem::path corruptions;
  /// The scenario's name in the log header and the summary ("" = `scenario` as given). A
  /// sweep job names its generated scenario relative to the sweep folder, so that the log's
  /// bytes do not depend on where the folder lies.
  std::string scenario_name;
};

/// The run setup a parsed scenario gives, every section read and checked (robots and their
/// paths, sensors, mapping, corruptions, expectations) with the request's overrides; builds
/// nothing. Throws ScenarioError / OptionError at the bad value.
RunSetup ReadRunSetup(const scenes::Scenario& scenario, const RunRequest& request);

/// Reads and validates the scenario (robots on free floor, sensor names, options), builds
/// the scene, makes an EGL context when rendering, runs, and writes the outputs. Nothing is
/// written before everything validated. Throws ScenarioError / std::invalid_argument /
/// ModelLoadError / OutputError. `progress(t_sim_s, duration_s)` is called after each step.
RunOutcome RunScenarioFile(const RunRequest& request, const std::atomic<bool>* stop = nullptr,
                           const std::function<void(double, double)>& progress = {});

/// Everything RunScenarioFile does before the first step (read, validate, build, mount the
/// sensors), and nothing after: no step runs and nothing is written. Throws as it does.
void CheckScenarioFile(const RunRequest& request);

}  // namespace mjr::run
