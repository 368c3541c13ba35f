#include "apps/visibility_sweep_command.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/progress_bar.h"
#include "run/visibility_sweep.h"
#include "scenes/scenario.h"

namespace mjr::app {
namespace {

struct VisibilitySweepArgs {
  std::string scenario;
  std::string out;
  std::string visibilities = "inf,30,15,8,4";
  double duration = 0;
  int workers = 1;
  bool quiet = false;
};

const ProgressStyle kRunProgress{"runs", "runs/s", 0, 30};

int RunVisibilitySweepCommand(const VisibilitySweepArgs& a) {
  run::VisibilitySweepRequest rq;
  // As given: each run (a child in this folder) records it in its log, whose bytes then do
  // not depend on where the scenario lies.
  rq.scenario = a.scenario;
  rq.out = a.out;
  rq.visibilities = run::ParseVisibilities(a.visibilities);
  if (a.duration > 0) rq.duration_s = a.duration;
  rq.workers = a.workers;
  rq.exe = std::filesystem::read_symlink("/proc/self/exe");
  scenes::LoadScenario(rq.scenario);  // a bad scenario fails here, before any run
  ProgressBar bar(static_cast<double>(rq.visibilities.size()), 0, a.quiet ? nullptr : stderr,
                  kRunProgress);
  const auto points = run::RunVisibilitySweep(
      rq, [&](size_t done, size_t) { bar.Update(static_cast<double>(done)); });
  bar.Finish();
  run::WriteVisibilitySweep(rq.out, a.scenario, points);
  std::printf("%zu visibilities:", points.size());
  for (const run::VisibilityPoint& p : points) {
    std::printf(" %s vision %d/%d VictimSensor %d/%d;", run::VisibilityName(p.visibility_m).c_str(),
                p.vision.found, p.vision.total, p.victim_sensor.found, p.victim_sensor.total);
  }
  std::printf(" %s/visibility.{csv,md,json,png}\n", a.out.c_str());
  return 0;
}

}  // namespace

std::function<int()> AddVisibilitySweepCommand(CLI::App& app) {
  auto args = std::make_shared<VisibilitySweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "visibility-sweep",
      "Run a scenario at each dust visibility: victims found, range and error per sensor");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "Sweep folder (vis_<V>/ runs, visibility.{csv,md,json,png})")
      ->required();
  cmd->add_option("--visibilities", args->visibilities,
                  "Dust visibilities, metres, inf = clear air, comma separated")
      ->capture_default_str();
  cmd->add_option("--duration", args->duration,
                  "Simulated seconds of each run (default: the scenario's duration_s)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--workers", args->workers, "Runs at once (each a process)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  return [cmd, args]() -> int { return cmd->parsed() ? RunVisibilitySweepCommand(*args) : -1; };
}

}  // namespace mjr::app
