#pragma once
// Parameter sweeps (`mjrescue sweep`, docs/sweeps.md): one base scenario run at every point
// of a grid of axes. A sweep file names the scenario and the axes:
//
//   scenario: ../scenarios/office_patrol.yaml   # relative to the sweep file
//   duration_s: 30                              # optional: each job's simulated seconds
//   render: false                               # optional, default true
//   grid:                                       # any of these, each a non-empty list
//     seeds: [1, 2]                             # the scenario's seed:
//     worlds: [office, warehouse]               # its world:
//     dust: [0, 15, 8]                          # depth_haze visibility, m (0 = clear)
//     resolution: [[400, 300], [640, 480]]      # every robot's camera width, height
//     cascades: [[face_frontal], [face_frontal_aug, chair]]   # sensors.vision.cascades
//     sensors: [[laser, victim_sensor, odometry]]             # entries of sensors: kept
//
// Jobs are the grid's points in row-major order over seeds × worlds × dust × resolution ×
// cascades × sensors (the last axis fastest), numbered 0..N-1. Job i runs in
// DIR/jobs/NNNN/ (its generated scenario.yaml, the run's outputs, and result.json written
// last, atomically); a job folder without result.json is unfinished and is run again.
// DIR/sweep.json lists the expanded jobs; results.{csv,md}, plots/ and timing.csv are made
// from sweep.json and the results alone, so they are the same bytes whatever the number of
// workers and whatever order the jobs finished in.
//
// This header holds the sweep file, its expansion and one job's run (what a worker process
// does); run/sweep_workers.cc runs jobs in local child processes, run/sweep_report.cc
// writes the combined tables and plots, run/sweep_cluster.cc writes Slurm and Kubernetes
// job files.

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mjr::run {

/// A malformed sweep file or an invalid job: "file:line:column: message (value 'x')", or
/// "file: job 3 (seeds 2, worlds warehouse): ..." for a job whose scenario fails.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit codes of `mjrescue sweep` (and of one job's worker, `--job-index`).
enum SweepExit : int {
  kSweepOk = 0,                  ///< every job finished with status ok
  kSweepError = 1,               ///< bad input or an error; a job: recorded as "error"
  kSweepExpectationsFailed = 3,  ///< every job finished, some with "expectations_failed"
  kSweepIncomplete = 4,          ///< some job failed ("error") or has no result.json
  kSweepInterrupted = 130,       ///< SIGINT or SIGTERM
};

/// result.json's "status" of a finished job.
inline constexpr const char* kJobOk = "ok";
inline constexpr const char* kJobError = "error";
inline constexpr const char* kJobExpectationsFailed = "expectations_failed";

/// The axes a grid may hold, in expansion order.
const std::vector<std::string>& SweepAxisNames();

/// One axis of a grid.
struct SweepAxis {
  std::string name;                          ///< one of SweepAxisNames()
  std::vector<YAML::Node> values;            ///< as written, with their marks
  std::vector<nlohmann::ordered_json> json;  ///< each value in sweep.json and result.json
  std::vector<std::string> labels;           ///< each value in tables and plots
};

/// A parsed, checked sweep file.
struct Sweep {
  std::string file;                  ///< the sweep file as given (messages)
  std::string scenario_as_written;   ///< its `scenario:` value
  std::filesystem::path scenario;    ///< that file, relative to the sweep file's folder
  std::string description;           ///< optional free text
  std::optional<double> duration_s;  ///< each job's simulated seconds (default: the scenario's)
  bool render = true;                ///< false: no cameras (`mjrescue run --no-render`)
  std::vector<SweepAxis> axes;       ///< those the grid gives, in expansion order
  /// The base scenario's document, relative cascade files made absolute.
  YAML::Node base;

  /// The number of jobs: the product of the axes' sizes.
  size_t job_count() const;
};

/// One point of the grid.
struct GridJob {
  size_t index = 0;            ///< 0..N-1
  std::vector<size_t> choice;  ///< per axis of Sweep::axes, the index of its value
};

/// Reads and checks a sweep file and its base scenario (which must load). Every axis value
/// is checked in the sweep file's terms. Throws SweepError (or the scenario's ScenarioError).
Sweep LoadSweep(const std::filesystem::path& file);

/// The jobs, in index order.
std::vector<GridJob> ExpandSweep(const Sweep& sweep);

/// A job's folder name: its index zero-padded to 4 digits (more when N > 10000): "0003".
std::string JobName(size_t index, size_t job_count);

/// A job's axis values: {"seeds": 2, "dust": 15.0, ...} in the axes' order.
nlohmann::ordered_json JobAxes(const Sweep& sweep, const GridJob& job);

/// A job in messages: "job 3 (seeds 2, dust 15)".
std::string JobLabel(const Sweep& sweep, const GridJob& job);

/// The job's scenario: the base document with the job's edits (seed, world, a depth_haze
/// stage appended to corruptions:, the robots' camera size, the vision cascades, the
/// sensors kept), as YAML text with a header comment. `with_dust` false leaves the dust edit
/// out (for checking). Throws SweepError at the axis value that cannot be applied.
std::string JobScenarioYaml(const Sweep& sweep, const GridJob& job, bool with_dust = true);

/// Checks every job's scenario before any job runs: each distinct scenario (the dust stage
/// aside, which LoadSweep checked) is read, built and mounted as `mjrescue run` would, with
/// no simulated step, in a temporary folder. Throws SweepError naming the job and its axis
/// values.
void ValidateSweep(const Sweep& sweep, const std::vector<GridJob>& jobs);

/// DIR/sweep.json: the sweep's settings, axes and the expanded jobs; no paths but the
/// sweep file's name and its `scenario:` as written, so the bytes do not depend on where
/// the sweep runs.
std::string SweepJsonText(const Sweep& sweep, const std::vector<GridJob>& jobs);

/// Writes DIR/sweep.json, or checks that the one there is the same. Throws SweepError when
/// DIR holds another sweep.
void WriteSweepJson(const std::filesystem::path& dir, const std::string& sweep_json);

/// DIR/jobs/NNNN.
std::filesystem::path JobDir(const std::filesystem::path& dir, const Sweep& sweep,
                             const GridJob& job);

/// result.json's metrics from a run's summary.json: simulated_s, collisions, and per
/// sensor and family of summary["objects"] (vision: victims, hands, chairs, plants;
/// victim_sensor: victims) total, found, in_view, false_reports, median_range_m and
/// median_error_m (null when none was found), flat: "vision.victims.found". No wall-clock
/// figures.
nlohmann::ordered_json SweepMetrics(const nlohmann::ordered_json& summary);

/// Writes a job's result.json atomically: index, job, axes, status, message (when given),
/// metrics (when given), timing (when given).
void WriteJobResult(const std::filesystem::path& job_dir, const Sweep& sweep, const GridJob& job,
                    const std::string& status, const std::string& message,
                    const nlohmann::ordered_json& metrics, const nlohmann::ordered_json& timing);

/// Whether a job folder holds a finished job: a result.json whose status is not "error".
/// A job that ended in an error (a full disk, a file missing then) runs again on the next
/// invocation.
bool JobFinished(const std::filesystem::path& job_dir);

/// Runs one job in this process (what each worker does, and a Slurm or Kubernetes task):
/// returns at once when it is finished (JobFinished); otherwise writes DIR/sweep.json when
/// missing, empties the job folder but for job.log, writes scenario.yaml, runs it
/// (run::RunScenarioFile into the job folder) and writes result.json last. Returns
/// kSweepOk, or kSweepInterrupted (no result.json) when *stop was set. A run that throws
/// gets result.json with status "error" and the message before the exception goes on.
///
/// Test hook, documented in docs/sweeps.md: with MJRESCUE_SWEEP_CRASH_ONCE=I (or I:CODE) in
/// the environment, job I's worker aborts (or exits with CODE) before its run, once per
/// sweep folder (the marker DIR/jobs/.crash_once_NNNN records that it did).
int RunSweepJob(const Sweep& sweep, const std::vector<GridJob>& jobs, size_t index,
                const std::filesystem::path& dir, const std::atomic<bool>* stop = nullptr);

// ---- Local workers (run/sweep_workers.cc) ----

struct LocalSweepOptions {
  std::filesystem::path dir;                ///< the sweep folder
  std::filesystem::path sweep_file;         ///< the sweep file, as the workers are given it
  int workers = 1;                          ///< child processes at once, >= 1
  int retries = 2;                          ///< reruns of a job whose worker crashed, >= 0
  const std::atomic<bool>* stop = nullptr;  ///< set: stop the workers and return
  /// Called with (finished jobs, all jobs) at the start and after each job.
  std::function<void(size_t, size_t)> progress;
};

struct LocalSweepOutcome {
  size_t kept = 0;  ///< jobs finished before this call
  size_t ran = 0;   ///< jobs finished by this call
  bool interrupted = false;
  std::vector<std::string> problems;  ///< jobs left unfinished, with why and their job.log
};

/// Locks DIR (DIR/.sweep.lock; SweepError when another sweep holds it), writes
/// DIR/sweep.json (or checks it), keeps finished jobs (their scenario.yaml must be
/// the one the sweep generates now), removes unfinished job folders, and runs the others
/// in `workers` child processes: `/proc/self/exe sweep SWEEP --out DIR --job-index I
/// --quiet`, output to the job's job.log. A worker that dies by a signal or exits with a
/// code other than 0, 1 and 3 is run again up to `retries` times; exit 1 and 3 without a
/// result.json get one from here (status "error" with job.log's last line, or
/// "expectations_failed"). On *stop the workers get SIGTERM (SIGKILL after 20 s) and the
/// unfinished jobs stay unfinished. Throws SweepError / OutputError.
LocalSweepOutcome RunSweepLocally(const Sweep& sweep, const std::vector<GridJob>& jobs,
                                  const LocalSweepOptions& options);

// ---- Combined outputs (run/sweep_report.cc) ----

/// What collecting a sweep folder found.
struct SweepCollection {
  size_t jobs = 0;
  size_t ok = 0, errors = 0, expectations_failed = 0;
  std::vector<std::string> unfinished;  ///< job names with a folder but no result.json
  std::vector<std::string> missing;     ///< job names with no folder
  /// "NNNN: error: message" of each job whose status is "error" (the next invocation reruns it).
  std::vector<std::string> failed;
  /// kSweepOk, kSweepExpectationsFailed or kSweepIncomplete.
  int exit_code() const;
};

/// Reads DIR/sweep.json and every job's result.json and writes, atomically, results.csv
/// and results.md (one row per job in index order; jobs without result.json as
/// "missing"), plots/<metric>_vs_<axis>.png for each axis of more than one value, and
/// timing.csv (the wall-clock figures). Throws SweepError when sweep.json is missing or
/// malformed, OutputError when writing fails.
SweepCollection CollectSweep(const std::filesystem::path& dir);

// ---- Cluster job files (run/sweep_cluster.cc) ----

/// A Slurm array job: one task per job, each `<exe> sweep <sweep> --out <dir> --job-index
/// $SLURM_ARRAY_TASK_ID --quiet` with EGL_PLATFORM=surfaceless, output to
/// <dir>/jobs/slurm-%A_%a.out. Paths are used as given (make them absolute).
std::string SlurmScript(const std::string& job_name, size_t job_count,
                        const std::filesystem::path& exe, const std::filesystem::path& sweep_file,
                        const std::filesystem::path& dir);

struct KubernetesJobOptions {
  std::string name;  ///< metadata.name (a DNS label)
  std::string image = "mjrescue:latest";
  std::string pvc = "mjrescue-data";  ///< PersistentVolumeClaim of the shared folder
  std::string mount = "/data";        ///< where it is mounted in the container
  std::filesystem::path sweep_file;   ///< relative to the shared folder's root
  std::filesystem::path dir;          ///< relative to the shared folder's root
  size_t completions = 1;             ///< the number of jobs
  int parallelism = 1;
  int backoff_limit = 2;
};

/// A batch/v1 Job with completionMode Indexed: pod i runs job $JOB_COMPLETION_INDEX with
/// the shared folder mounted; exits 1 and 3 (recorded in result.json) count as completions,
/// so only crashes are retried. Throws SweepError for a path that leaves the shared folder.
std::string KubernetesJob(const KubernetesJobOptions& options);

/// A Kubernetes name from free text: lower case, [a-z0-9-], at most 63 characters.
std::string KubernetesName(const std::string& text);

}  // namespace mjr::run
