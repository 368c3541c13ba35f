#pragma once
// Wiring of one run: a scene document gains the scenario's robots, is loaded into MuJoCo,
// and the robots' sensors are mounted into a SimLoop whose records go to DIR/log.jsonl;
// DIR/summary.json is written at the end. Used by `mjrescue run` and the benchmark.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/mjcf.h"
#include "scenes/robots_config.h"
#include "sim/model.h"
#include "sim/sim_loop.h"

namespace mjr::sensor {

/// What the scenario says about a run.
struct RunSetup {
  std::string scenario_file;               ///< for the log header and messages
  std::string world;                       ///< world name, for the log header
  uint64_t seed = 0;                       ///< run seed (sensor noise streams derive from it)
  double duration_s = 60;                  ///< simulated seconds
  std::vector<scenes::RobotConfig> robots;
  scenes::SensorsConfig sensors;
};

/// How to run it.
struct RunOptions {
  bool render = true;          ///< false: camera sensors are not mounted (--no-render)
  double time_step_s = 0.02;   ///< loop time step, seconds
  int save_every = 0;          ///< save every Nth camera frame (0 = none)
  std::filesystem::path frames_dir;  ///< where: frames_dir/<robot>/<frame>/ (if save_every)
};

/// Result of Run(), with the wall-clock figures that only the summary carries.
struct RunOutcome {
  LoopResult loop;
  double wall_s = 0;
  double real_time_factor = 0;  ///< simulated seconds per wall second
  size_t log_lines = 0;
  nlohmann::ordered_json summary;
};

/// A prepared run: model loaded, robots and sensors built. Construction validates
/// everything and touches no output; a camera sensor needs a current OpenGL context
/// (EglContext) from construction to destruction.
class ScenarioRun {
 public:
  /// Throws std::invalid_argument / ModelLoadError / MujocoError on bad input.
  ScenarioRun(scenes::MjcfDocument doc, RunSetup setup, RunOptions options);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// Runs to the end (or until *stop), writing out_dir/log.jsonl as it goes and
  /// out_dir/summary.json at the end. `progress(t_sim_s)` is called after each step.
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
};

/// Adds each robot's body (scenes/robot_asset.h) to `doc` at its start pose.
void AddRobots(scenes::MjcfDocument& doc, const std::vector<scenes::RobotConfig>& robots);


}  // namespace mjr::sensor
