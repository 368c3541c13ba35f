#include "apps/run_command.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "common/progress_bar.h"
#include "scenes/robots_config.h"
#include "scenes/scenario.h"
#include "sensor/scenario_run.h"
#include "sim/egl_context.h"

namespace mjr::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  bool no_render = false;
  double time_step = 0.02;
  double duration = 0;
  int save_every = 0;
  bool quiet = false;
};

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop.store(true); }

int RunRun(const RunArgs& a) {
  // Validate everything before touching the output folder.
  const scenes::Scenario scenario = scenes::LoadScenario(a.scenario);
  sensor::RunSetup setup;
  setup.scenario_file = scenario.file;
  setup.world = scenario.world;
  setup.seed = scenario.seed;
  setup.duration_s = a.duration > 0 ? a.duration : scenario.duration_s;
  setup.robots = scenes::ParseRobots(scenario.robots, scenario.file);
  setup.sensors = scenes::ParseSensors(scenario.sensors, scenario.file);
  if (setup.robots.empty()) {
    throw scenes::ScenarioError(scenario.file + ": no robots: the scenario needs a robots: list");
  }
  scenes::BuiltScene scene = scenes::BuildScenario(scenario);
  for (const scenes::RobotConfig& r : setup.robots) {
    if (!scene.floor.IsFree(r.start.x_m, r.start.y_m, 0.3)) {
      throw scenes::ScenarioError(r.where + ": robot '" + r.name + "' starts on an obstacle (value '" +
                                  std::to_string(r.start.x_m) + ", " + std::to_string(r.start.y_m) + "')");
    }
  }
  sensor::RunOptions options;
  options.render = !a.no_render;
  options.time_step_s = a.time_step;
  options.save_every = a.save_every;
  options.frames_dir = std::filesystem::path(a.out) / "frames";
  std::unique_ptr<EglContext> egl;
  if (options.render) egl = EglContext::Create();
  sensor::ScenarioRun run(std::move(scene.doc), setup, options);

  // Stop cleanly on SIGINT/SIGTERM: the loop finishes its step and writes the end record.
  g_stop.store(false);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  ProgressBar bar(setup.duration_s, 0, a.quiet ? nullptr : stderr, {"s sim", "x real time", 1, 30});
  const sensor::RunOutcome out = run.Run(a.out, &g_stop, [&bar](double t) { bar.Update(t); });
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  bar.Finish();
  std::printf("%s %.1f s simulated in %.1f s (%.2fx real time), %zu log lines, %zu collisions: %s/log.jsonl, %s/summary.json\n",
              out.loop.interrupted ? "interrupted after" : "ran", out.loop.simulated_s, out.wall_s,
              out.real_time_factor, out.log_lines, out.loop.collisions.size(), a.out.c_str(),
              a.out.c_str());
  return out.loop.interrupted ? 130 : 0;
}

}  // namespace

std::function<int()> AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario's robots and sensors headless");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "Output folder (log.jsonl, summary.json)")->required();
  cmd->add_flag("--no-render", args->no_render, "Do not render the robot cameras");
  cmd->add_option("--time-step", args->time_step, "Loop time step, seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", args->duration,
                  "Simulated seconds (default: the scenario's duration_s)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--save-frames", args->save_every,
                  "Save every Nth camera frame under DIR/frames/<robot>/ (0 = none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  return [cmd, args]() -> int { return cmd->parsed() ? RunRun(*args) : -1; };
}

}  // namespace mjr::app
