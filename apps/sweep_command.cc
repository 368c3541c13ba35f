#include "apps/sweep_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "common/file_io.h"
#include "common/progress_bar.h"
#include "run/sweep.h"

namespace mjr::app {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string sweep;
  std::string out;
  int workers = 1;
  int retries = 2;
  long job_index = -1;
  std::string emit;
  std::string image = "mjrescue:latest";
  std::string pvc = "mjrescue-data";
  std::string mount = "/data";
  bool quiet = false;
  std::string collect_dir;
};

const ProgressStyle kJobProgress{"jobs", "jobs/s", 0, 30};

std::atomic<bool> g_stop{false};
extern "C" void OnSweepSignal(int) { g_stop.store(true); }

// SIGINT and SIGTERM set g_stop while it lives.
class StopOnSignals {
 public:
  StopOnSignals() {
    g_stop.store(false);
    std::signal(SIGINT, OnSweepSignal);
    std::signal(SIGTERM, OnSweepSignal);
  }
  ~StopOnSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
};

std::string Names(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

int Report(const fs::path& dir, const run::SweepCollection& c) {
  std::printf(
      "%zu jobs: %zu ok, %zu expectations failed, %zu error, %zu without result.json: "
      "%s/results.{csv,md}, %s/plots/, %s/timing.csv\n",
      c.jobs, c.ok, c.expectations_failed, c.errors, c.unfinished.size() + c.missing.size(),
      dir.c_str(), dir.c_str(), dir.c_str());
  if (!c.unfinished.empty())
    std::fprintf(stderr, "mjrescue: sweep: unfinished jobs (no result.json): %s\n",
                 Names(c.unfinished).c_str());
  if (!c.missing.empty())
    std::fprintf(stderr, "mjrescue: sweep: jobs never started (no folder): %s\n",
                 Names(c.missing).c_str());
  for (const std::string& f : c.failed)  // run again by the next invocation
    std::fprintf(stderr, "mjrescue: sweep: job %s\n", f.c_str());
  return c.exit_code();
}

int EmitSlurm(const SweepArgs& a, const run::Sweep& sweep, const std::vector<run::GridJob>& jobs,
              const fs::path& out) {
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  const std::string script =
      run::SlurmScript("mjrescue-" + fs::path(a.sweep).stem().string(), jobs.size(), exe,
                       fs::absolute(a.sweep).lexically_normal(), out);
  fs::create_directories(out / "jobs");  // Slurm opens the tasks' output files there
  run::WriteSweepJson(out, run::SweepJsonText(sweep, jobs));
  WriteFileAtomic(out / "sweep.sbatch", script);
  std::printf(
      "%zu jobs: %s/sweep.sbatch, %s/sweep.json\nsubmit:  sbatch %s/sweep.sbatch\n"
      "then:    mjrescue sweep collect %s   (tables and plots of the finished jobs)\n",
      jobs.size(), out.c_str(), out.c_str(), out.c_str(), out.c_str());
  return run::kSweepOk;
}

int EmitKubernetes(const SweepArgs& a, const run::Sweep& sweep,
                   const std::vector<run::GridJob>& jobs, const fs::path& out) {
  run::KubernetesJobOptions k;
  k.name = run::KubernetesName("mjrescue-sweep-" + fs::path(a.sweep).stem().string());
  k.image = a.image;
  k.pvc = a.pvc;
  k.mount = a.mount;
  k.sweep_file = a.sweep;
  k.dir = a.out;
  k.completions = jobs.size();
  k.parallelism = a.workers;
  k.backoff_limit = a.retries;
  const std::string manifest = run::KubernetesJob(k);
  fs::create_directories(out / "jobs");
  run::WriteSweepJson(out, run::SweepJsonText(sweep, jobs));
  WriteFileAtomic(out / "sweep-job.yaml", manifest);
  std::printf(
      "%zu jobs: %s/sweep-job.yaml, %s/sweep.json\nsubmit:  kubectl apply -f %s/sweep-job.yaml"
      "   (%s must be the root of the claim %s, mounted at %s)\n"
      "watch:   kubectl get job %s\nthen:    mjrescue sweep collect %s\n",
      jobs.size(), out.c_str(), out.c_str(), out.c_str(), fs::current_path().c_str(), a.pvc.c_str(),
      a.mount.c_str(), k.name.c_str(), out.c_str());
  return run::kSweepOk;
}

int RunSweepCommand(const SweepArgs& a) {
  if (a.sweep.empty() || a.out.empty()) {
    std::fprintf(stderr,
                 "mjrescue: sweep: give SWEEP.yaml and --out DIR, or `sweep collect DIR` "
                 "(see --help)\n");
    return 2;
  }
  const run::Sweep sweep = run::LoadSweep(a.sweep);
  const std::vector<run::GridJob> jobs = run::ExpandSweep(sweep);
  const fs::path out = fs::absolute(a.out).lexically_normal();

  // One job in this process: a local worker's, or a cluster task's.
  if (a.job_index >= 0) {
    StopOnSignals signals;
    const size_t index = static_cast<size_t>(a.job_index);
    const int rc = run::RunSweepJob(sweep, jobs, index, out, &g_stop);
    if (index < jobs.size()) {
      std::printf("%s: %s\n", run::JobLabel(sweep, jobs[index]).c_str(),
                  rc == run::kSweepOk
                      ? (run::JobDir(out, sweep, jobs[index]) / "result.json").c_str()
                      : "interrupted, no result.json");
    }
    return rc;
  }

  run::ValidateSweep(sweep, jobs);  // every job's scenario, before anything is written
  if (a.emit == "slurm") return EmitSlurm(a, sweep, jobs, out);
  if (a.emit == "k8s") return EmitKubernetes(a, sweep, jobs, out);

  StopOnSignals signals;
  std::unique_ptr<ProgressBar> bar;
  run::LocalSweepOptions o;
  o.dir = out;
  o.sweep_file = fs::absolute(a.sweep).lexically_normal();
  o.workers = a.workers;
  o.retries = a.retries;
  o.stop = &g_stop;
  o.progress = [&](size_t done, size_t total) {
    if (!bar) {
      bar = std::make_unique<ProgressBar>(static_cast<double>(total), static_cast<double>(done),
                                          a.quiet ? nullptr : stderr, kJobProgress);
    }
    bar->Update(static_cast<double>(done));
  };
  const run::LocalSweepOutcome outcome = run::RunSweepLocally(sweep, jobs, o);
  if (bar) bar->Finish();
  for (const std::string& p : outcome.problems)
    std::fprintf(stderr, "mjrescue: sweep: %s\n", p.c_str());
  if (outcome.interrupted) {
    std::printf(
        "interrupted: %zu of %zu jobs finished (%zu kept, %zu run now); the same "
        "command goes on from there\n",
        outcome.kept + outcome.ran, jobs.size(), outcome.kept, outcome.ran);
    return run::kSweepInterrupted;
  }
  std::printf("%zu jobs kept from before, %zu run now with %d worker(s)\n", outcome.kept,
              outcome.ran, a.workers);
  return Report(out, run::CollectSweep(out));
}

}  // namespace

std::function<int()> AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over a grid of seeds, worlds, dust, resolutions, cascades and "
      "sensors (docs/sweeps.md)");
  cmd->add_option("sweep", args->sweep, "Sweep YAML file");
  cmd->add_option("--out", args->out,
                  "Sweep folder (sweep.json, jobs/NNNN/, results.{csv,md}, plots/, timing.csv)");
  cmd->add_option("--workers", args->workers,
                  "Jobs at once, each a process (with --emit k8s: the Job's parallelism)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--retries", args->retries,
                  "Reruns of a job whose worker crashed (with --emit k8s: backoffLimit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  cmd->add_option("--job-index", args->job_index,
                  "Run only job I in this process (what each worker and cluster task does)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--emit", args->emit,
                  "Write a Slurm array script (DIR/sweep.sbatch) or a Kubernetes Job "
                  "(DIR/sweep-job.yaml) instead of running")
      ->check(CLI::IsMember({"slurm", "k8s"}));
  cmd->add_option("--image", args->image, "--emit k8s: container image")->capture_default_str();
  cmd->add_option("--pvc", args->pvc,
                  "--emit k8s: PersistentVolumeClaim of the shared folder (SWEEP and --out "
                  "relative to its root)")
      ->capture_default_str();
  cmd->add_option("--mount", args->mount, "--emit k8s: where the claim is mounted")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  CLI::App* collect =
      cmd->add_subcommand("collect",
                          "Write a sweep folder's results.{csv,md}, plots/ and timing.csv from its "
                          "sweep.json and the jobs' result.json files");
  collect->add_option("dir", args->collect_dir, "Sweep folder")->required();
  cmd->require_subcommand(0, 1);
  return [cmd, collect, args]() -> int {
    if (!cmd->parsed()) return -1;
    if (collect->parsed()) return Report(args->collect_dir, run::CollectSweep(args->collect_dir));
    return RunSweepCommand(*args);
  };
}

}  // namespace mjr::app
