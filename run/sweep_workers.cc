// Local workers of a sweep (run/sweep.h, RunSweepLocally): each job in a child process
// `/proc/self/exe sweep SWEEP --out DIR --job-index I --quiet`, its output in the job's
// job.log, `workers` at a time, crashed workers run again.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/file_io.h"
#include "run/sweep.h"

extern char** environ;

namespace mjr::run {
namespace {

namespace fs = std::filesystem;

// A worker process at work.
struct Worker {
  pid_t pid = -1;
  size_t index = 0;  // of the job
  int attempt = 1;   // 1 = first
};

// The last non-empty line of a job's log, without main()'s "mjrescue: error: ".
std::string LastLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  const std::string prefix = "mjrescue: error: ";
  if (last.rfind(prefix, 0) == 0) last = last.substr(prefix.size());
  return last.empty() ? "the worker exited with 1 and printed nothing" : last;
}

// How a worker ended, in words.
std::string Ending(int status) {
  if (WIFSIGNALED(status)) {
    return "died by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  return "exited with " + std::to_string(WEXITSTATUS(status));
}

// Appends a line of ours to the job's log.
void Note(const fs::path& log, const std::string& line) {
  std::ofstream(log, std::ios::app) << "mjrescue sweep: " << line << "\n";
}

// Starts job `index`'s worker. Throws OutputError when it cannot.
pid_t Spawn(const LocalSweepOptions& o, const fs::path& job_dir, size_t index, int attempt) {
  std::error_code ec;
  fs::create_directories(job_dir, ec);
  if (ec) throw OutputError(job_dir.string() + ": cannot create folder: " + ec.message());
  const std::string log = (job_dir / "job.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(
      &actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND | (attempt == 1 ? O_TRUNC : 0), 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  const std::string sweep = o.sweep_file.string(), dir = o.dir.string(),
                    job = std::to_string(index);
  std::vector<const char*> argv = {exe.c_str(),   "sweep",     sweep.c_str(), "--out", dir.c_str(),
                                   "--job-index", job.c_str(), "--quiet",     nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr,
                             const_cast<char* const*>(argv.data()), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw OutputError(job_dir.string() + ": cannot start a worker: " + std::strerror(rc));
  return pid;
}

// Holds DIR/.sweep.lock (flock) for its life, so that two sweeps never run in one folder.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    const fs::path file = dir / ".sweep.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError(file.string() + ": cannot open: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw SweepError(dir.string() + ": another mjrescue sweep is running in this folder");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Stops the workers: SIGTERM (each finishes its step and its log), SIGKILL after 20 s.
void StopAll(std::vector<Worker>& running) {
  for (const Worker& w : running) ::kill(w.pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!running.empty()) {
    for (size_t i = 0; i < running.size();) {
      int status = 0;
      if (::waitpid(running[i].pid, &status, WNOHANG) == running[i].pid) {
        running.erase(running.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    if (running.empty()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (const Worker& w : running) {
        ::kill(w.pid, SIGKILL);
        int status = 0;
        ::waitpid(w.pid, &status, 0);
      }
      running.clear();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

LocalSweepOutcome RunSweepLocally(const Sweep& sweep, const std::vector<GridJob>& jobs,
                                  const LocalSweepOptions& o) {
  if (o.workers < 1) throw std::invalid_argument("--workers must be at least 1");
  if (o.retries < 0) throw std::invalid_argument("--retries must be at least 0");
  auto stopping = [&] { return o.stop && o.stop->load(); };
  std::error_code ec;
  fs::create_directories(o.dir / "jobs", ec);
  if (ec) throw OutputError((o.dir / "jobs").string() + ": cannot create folder: " + ec.message());
  const FolderLock lock(o.dir);
  RemoveStaleTemporaries(o.dir, /*recursive=*/false);  // what a kill -9 left (job folders go below)
  WriteSweepJson(o.dir, SweepJsonText(sweep, jobs));

  // Finished jobs are kept (when they are the jobs this sweep makes); unfinished ones and
  // those that ended in an error go.
  LocalSweepOutcome outcome;
  std::deque<Worker> queue;
  for (const GridJob& job : jobs) {
    const fs::path job_dir = JobDir(o.dir, sweep, job);
    if (JobFinished(job_dir)) {
      const fs::path scenario = job_dir / "scenario.yaml";
      if (fs::exists(scenario) && ReadFileBytes(scenario) != JobScenarioYaml(sweep, job)) {
        throw SweepError(scenario.string() +
                         ": differs from the scenario the sweep makes for this job now (did "
                         "the base scenario change?); remove the job's folder to run it again, "
                         "or give another --out");
      }
      ++outcome.kept;
      continue;
    }
    fs::remove_all(job_dir);
    queue.push_back({-1, job.index, 1});
  }

  const size_t total = jobs.size();
  size_t finished = outcome.kept;
  if (o.progress) o.progress(finished, total);
  std::vector<Worker> running;
  while (!queue.empty() || !running.empty()) {
    if (stopping()) break;
    while (static_cast<int>(running.size()) < o.workers && !queue.empty()) {
      Worker w = queue.front();
      queue.pop_front();
      w.pid = Spawn(o, JobDir(o.dir, sweep, jobs[w.index]), w.index, w.attempt);
      running.push_back(w);
    }
    bool reaped = false;
    for (size_t i = 0; i < running.size();) {
      int status = 0;
      if (::waitpid(running[i].pid, &status, WNOHANG) != running[i].pid) {
        ++i;
        continue;
      }
      reaped = true;
      const Worker w = running[i];
      running.erase(running.begin() + static_cast<long>(i));
      const GridJob& job = jobs[w.index];
      const fs::path job_dir = JobDir(o.dir, sweep, job);
      const bool has_result = fs::exists(job_dir / "result.json");
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      // Exit 1 and 3 finish a job (recorded here when the worker could not); exit 0 should
      // have written result.json. Anything else is a crash, run again.
      if (code == kSweepError || code == kSweepExpectationsFailed || (code == 0 && has_result)) {
        if (!has_result && code == kSweepError) {
          WriteJobResult(job_dir, sweep, job, kJobError, LastLine(job_dir / "job.log"), nullptr,
                         nullptr);
        } else if (!has_result) {
          WriteJobResult(job_dir, sweep, job, kJobExpectationsFailed, "", nullptr, nullptr);
        }
        ++outcome.ran;
        ++finished;
        if (o.progress) o.progress(finished, total);
        continue;
      }
      if (stopping()) continue;  // stopped with the sweep: stays unfinished
      const std::string ending =
          code == 0 ? "exited with 0 but wrote no result.json" : Ending(status);
      if (w.attempt <= o.retries) {
        Note(job_dir / "job.log", "attempt " + std::to_string(w.attempt) + " " + ending +
                                      "; running the job again (attempt " +
                                      std::to_string(w.attempt + 1) + " of " +
                                      std::to_string(o.retries + 1) + ")");
        queue.push_back({-1, w.index, w.attempt + 1});
      } else {
        Note(job_dir / "job.log",
             "attempt " + std::to_string(w.attempt) + " " + ending + "; no retries left");
        outcome.problems.push_back(JobLabel(sweep, job) + ": the worker " + ending + " on " +
                                   std::to_string(w.attempt) + " attempt(s); see " +
                                   (job_dir / "job.log").string());
      }
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (stopping()) {
    outcome.interrupted = true;
    StopAll(running);
  }
  return outcome;
}

}  // namespace mjr::run
