#include "apps/run_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "common/file_io.h"
#include "common/progress_bar.h"
#include "run/expectations.h"
#include "run/scenario_run.h"

namespace mjr::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  bool no_render = false;
  double time_step = 0.02;
  double duration = 0;
  int save_every = 0;
  std::string corruptions;
  std::string junit;
  bool quiet = false;
};

const ProgressStyle kSimProgress{"s sim", "x real time", 1, 30};

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop.store(true); }

int RunRun(const RunArgs& a) {
  run::RunRequest request;
  request.scenario = a.scenario;
  request.out = a.out;
  request.render = !a.no_render;
  request.time_step_s = a.time_step;
  if (a.duration > 0) request.duration_s = a.duration;
  request.save_every = a.save_every;
  request.corruptions = a.corruptions;

  // Stop cleanly on SIGINT/SIGTERM: the loop finishes its step and writes the end record.
  g_stop.store(false);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::unique_ptr<ProgressBar> bar;
  const run::RunOutcome out = run::RunScenarioFile(request, &g_stop, [&](double t, double total) {
    if (!bar)
      bar = std::make_unique<ProgressBar>(total, 0, a.quiet ? nullptr : stderr, kSimProgress);
    bar->Update(t);
  });
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (bar) bar->Finish();
  std::printf(
      "%s %.1f s simulated in %.1f s (%.2fx real time), %zu log lines, %zu collisions: "
      "%s/log.jsonl, %s/summary.json\n",
      out.loop.interrupted ? "interrupted after" : "ran", out.loop.simulated_s, out.wall_s,
      out.real_time_factor, out.log_lines, out.loop.collisions.size(), a.out.c_str(),
      a.out.c_str());
  std::printf("report: %s\n", (std::filesystem::path(a.out) / "report.html").c_str());
  if (out.loop.interrupted) {
    std::printf("interrupted: expectations not checked\n");
    return kExitInterrupted;
  }
  for (const run::ExpectationResult& r : out.expectations) {
    std::printf("%s %s: %s\n", r.passed ? "pass" : "FAIL", r.expectation.Label().c_str(),
                r.detail.c_str());
  }
  if (!a.junit.empty()) {
    WriteFileAtomic(a.junit, run::JunitXml(out.summary.value("scenario", a.scenario),
                                           out.expectations, out.wall_s));
    std::printf("junit: %s\n", a.junit.c_str());
  }
  if (run::AllPassed(out.expectations)) {
    if (!out.expectations.empty())
      std::printf("all %zu expectations hold\n", out.expectations.size());
    return 0;
  }
  size_t failed = 0;
  for (const run::ExpectationResult& r : out.expectations) failed += !r.passed;
  std::printf("%zu of %zu expectations fail\n", failed, out.expectations.size());
  return run::kExitExpectationsFailed;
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
  cmd->add_option("--corruptions", args->corruptions,
                  "Corruption pipeline YAML that replaces the scenario's corruptions: "
                  "(docs/corruptions.md)");
  cmd->add_option("--junit", args->junit,
                  "Write the expectations as JUnit XML to FILE (one testcase each)");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->footer("Exit status: 0 every expectation holds, 3 some expectation fails, 1 bad input "
              "or error, 2 bad arguments, 130 interrupted (docs/ci.md).");
  return [cmd, args]() -> int { return cmd->parsed() ? RunRun(*args) : -1; };
}

}  // namespace mjr::app
