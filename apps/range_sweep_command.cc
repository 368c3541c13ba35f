#include "apps/range_sweep_command.h"

#include <cstdio>
#include <string>

#include "common/progress_bar.h"
#include "run/range_sweep.h"

namespace mjr::app {
namespace {

struct RangeSweepArgs {
  std::string config;
  std::string out;
  int workers = 2;
  bool quiet = false;
};

const ProgressStyle kStopProgress{"stops", "stops/s", 0, 30};

int RunRangeSweepCommand(const RangeSweepArgs& a) {
  // The config is read and validated before anything runs or is written.
  const run::RangeSweepConfig config = run::LoadRangeSweepConfig(a.config);
  const size_t stops = config.JobCount() * config.distances.Values().size();
  ProgressBar bar(static_cast<double>(stops), 0, a.quiet ? nullptr : stderr, kStopProgress);
  const run::RangeSweepResult result = run::RunRangeSweep(
      config, a.workers, [&](size_t done, size_t) { bar.Update(static_cast<double>(done)); });
  bar.Finish();
  run::WriteRangeSweep(a.out, result);
  std::printf("%zu jobs, %zu stops in %.1f s with %d worker(s):", result.jobs.size(),
              result.rows.size(), result.timings.wall_s, result.timings.workers);
  for (const run::DetectionCurve& c : run::DetectionCurves(result)) {
    if (c.max_range_m) {
      std::printf(" %s %.2f m", c.sensor.c_str(), *c.max_range_m);
    } else {
      std::printf(" %s none", c.sensor.c_str());
    }
  }
  std::printf(" (P >= 0.5); %s/range_sweep.{csv,json,md,png}\n", a.out.c_str());
  return 0;
}

}  // namespace

std::function<int()> AddRangeSweepCommand(CLI::App& app) {
  auto args = std::make_shared<RangeSweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "range-sweep",
      "P(detected | distance) of vision at each resolution and of the VictimSensor");
  cmd->add_option("config", args->config, "Range sweep YAML (scenes/range_sweeps/)")->required();
  cmd->add_option("--out", args->out, "Output folder (range_sweep.{csv,json,md,png})")
      ->required();
  cmd->add_option("--workers", args->workers, "Worker threads, each rendering its own jobs")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  return [cmd, args]() -> int { return cmd->parsed() ? RunRangeSweepCommand(*args) : -1; };
}

}  // namespace mjr::app
