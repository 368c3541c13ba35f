// `mjrescue sweep` end to end on the small shipped sweep (scenes/sweeps/tiny_no_render.yaml,
// 4 jobs without rendering): workers, resuming after a kill, retries, the recorded exit
// codes, collect, errors, and the Slurm and Kubernetes files.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include "tests/test_support.h"

namespace mjr {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kSource = MJRESCUE_SOURCE_DIR;
const std::string kTiny = (kSource / "scenes" / "sweeps" / "tiny_no_render.yaml").string();
const std::string kPatrol = (kSource / "scenes" / "sweeps" / "scenarios" / "office_laser.yaml").string();

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// `mjrescue sweep` of the small sweep into `out` with `args`, `env` (VAR=value) before it.
testing::CommandResult SweepTiny(const fs::path& out, const std::string& args,
                                 const std::string& env = "") {
  return testing::RunShell(env + " '" + MJRESCUE_BIN + "' sweep " + kTiny + " --out " + Q(out) +
                           " " + args);
}

// Starts the small sweep in the background (`prefix` before it, `args` after), waits until
// job 0 has finished, runs `signal` ($p is the sweep's process id), waits for the sweep and
// prints "rc=<its exit code>".
testing::CommandResult SignalTiny(const fs::path& out, const std::string& prefix,
                                  const std::string& args, const std::string& signal) {
  return testing::RunShell(
      prefix + " '" + MJRESCUE_BIN + "' sweep " + kTiny + " --out " + Q(out) + " " + args +
      " & p=$!; i=0; while [ ! -e " + Q(out / "jobs/0000/result.json") +
      " ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i+1)); done; " + signal + "; wait $p; echo rc=$?");
}

// The outputs that must not depend on the workers or the order jobs finished in.
std::map<std::string, std::string> Combined(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const char* f : {"sweep.json", "results.csv", "results.md"})
    out[f] = testing::ReadFile(dir / f);
  for (const auto& e : fs::directory_iterator(dir / "plots"))
    out["plots/" + e.path().filename().string()] = testing::ReadFile(e.path());
  return out;
}

// The reference: the small sweep with one worker, run once for the suite.
class SweepCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = new testing::TempDir();
    const auto r = SweepTiny(Ref(), "--quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    reference_ = new std::map<std::string, std::string>(Combined(Ref()));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete reference_dir_;
  }
  static fs::path Ref() { return reference_dir_->path() / "ref"; }
  static const std::map<std::string, std::string>& Reference() { return *reference_; }

  // Expects `dir`'s combined outputs to be the reference's bytes.
  static void ExpectReference(const fs::path& dir) {
    const auto got = Combined(dir);
    ASSERT_EQ(got.size(), Reference().size());
    for (const auto& [name, bytes] : Reference()) {
      ASSERT_TRUE(got.count(name)) << name;
      EXPECT_TRUE(got.at(name) == bytes) << name << " differs";
    }
  }

  static testing::TempDir* reference_dir_;
  static std::map<std::string, std::string>* reference_;
};

testing::TempDir* SweepCommandTest::reference_dir_ = nullptr;
std::map<std::string, std::string>* SweepCommandTest::reference_ = nullptr;

TEST_F(SweepCommandTest, TheReferenceHoldsEveryJobAndItsTables) {
  for (const char* job : {"0000", "0001", "0002", "0003"}) {
    for (const char* f : {"scenario.yaml", "job.log", "summary.json", "log.jsonl", "result.json"})
      EXPECT_TRUE(fs::exists(Ref() / "jobs" / job / f)) << job << "/" << f;
  }
  const auto result =
      nlohmann::json::parse(testing::ReadFile(Ref() / "jobs" / "0001" / "result.json"));
  EXPECT_EQ(result["status"], "ok");
  EXPECT_EQ(result["axes"]["seeds"], 1);
  EXPECT_EQ(result["axes"]["dust"], 8.0);
  EXPECT_EQ(result["metrics"]["simulated_s"], 30.0);
  EXPECT_FALSE(result["metrics"].contains("wall_s"));
  EXPECT_TRUE(result["timing"].contains("wall_s"));
  // Dust hazes the cameras only: the scenario gets the stage, the VictimSensor sees the same.
  EXPECT_THAT(testing::ReadFile(Ref() / "jobs" / "0001" / "scenario.yaml"),
              HasSubstr("corruptions:\n  - {name: depth_haze, visibility_m: 8}\n"));
  const std::string csv = Reference().at("results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_THAT(csv, HasSubstr("\n1,0001,1,8,laser+victim_sensor+odometry,ok,30,0,3,"));
  EXPECT_THAT(Reference().at("results.md"), HasSubstr("4 jobs (4 ok), without rendering"));
  EXPECT_TRUE(Reference().count("plots/victims_found_vs_seeds.png"));
  EXPECT_TRUE(Reference().count("plots/median_error_m_vs_dust.png"));
  EXPECT_THAT(testing::ReadFile(Ref() / "timing.csv"),
              HasSubstr("index,job,status,wall_s,real_time_factor\n0,0000,ok,"));
}

TEST_F(SweepCommandTest, TwoWorkersGiveTheSameCombinedBytesAsOne) {
  testing::TempDir dir;
  const auto r = SweepTiny(dir / "w2", "--workers 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 jobs kept from before, 4 run now with 2 worker(s)"));
  ExpectReference(dir / "w2");
}

TEST_F(SweepCommandTest, CollectWritesTheSameTablesFromTheResults) {
  testing::TempDir dir;
  fs::copy(Ref(), dir / "c", fs::copy_options::recursive);
  for (const char* f : {"results.csv", "results.md", "timing.csv"}) fs::remove(dir / "c" / f);
  fs::remove_all(dir / "c" / "plots");
  const auto r = testing::RunMjrescue("sweep collect " + Q(dir / "c"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("4 jobs: 4 ok, 0 expectations failed, 0 error, 0 without result.json"));
  ExpectReference(dir / "c");
  // A folder that is no sweep's.
  const auto bad = testing::RunMjrescue("sweep collect " + Q(dir.path()));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("sweep.json: missing; not a sweep folder"));
}

TEST_F(SweepCommandTest, AKilledSweepResumesWithoutRerunningFinishedJobs) {
  testing::TempDir dir;
  const fs::path out = dir / "k";
  // Kill the whole process group (the sweep and its workers) once job 0 has finished; setsid
  // gives the sweep a group of its own.
  const auto killed = SignalTiny(out, "setsid", "--quiet > /dev/null 2>&1", "kill -s KILL -- -$p");
  ASSERT_THAT(killed.output, HasSubstr("rc=137"));
  ASSERT_TRUE(fs::exists(out / "jobs" / "0000" / "result.json"));
  ASSERT_FALSE(fs::exists(out / "jobs" / "0003" / "result.json"));
  const auto result_time = fs::last_write_time(out / "jobs" / "0000" / "result.json");
  const auto log_time = fs::last_write_time(out / "jobs" / "0000" / "job.log");
  const auto r = SweepTiny(out, "--quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Job 0 was kept as it was: neither its worker's log nor its result was written again.
  EXPECT_EQ(fs::last_write_time(out / "jobs" / "0000" / "result.json"), result_time);
  EXPECT_EQ(fs::last_write_time(out / "jobs" / "0000" / "job.log"), log_time);
  EXPECT_THAT(r.output, Not(HasSubstr("0 jobs kept from before")));
  ExpectReference(out);
}

TEST_F(SweepCommandTest, SigtermStopsTheWorkersAndTheSameCommandGoesOn) {
  testing::TempDir dir;
  const fs::path out = dir / "t";
  const auto stopped = SignalTiny(out, "", "--workers 2 --quiet", "kill -TERM $p");
  EXPECT_THAT(stopped.output, HasSubstr("rc=130"));
  EXPECT_THAT(stopped.output, HasSubstr("interrupted: "));
  // No worker is left behind ("[x]": the pattern does not match pgrep's own shell).
  EXPECT_EQ(testing::RunShell("pgrep -f -- '--out " + out.string() + " --job-inde[x]'").exit_code,
            1);
  const auto r = SweepTiny(out, "--quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectReference(out);
}

TEST_F(SweepCommandTest, CrashedWorkersAreRunAgain) {
  testing::TempDir dir;
  const fs::path out = dir / "x";
  // Job 1's worker aborts once, job 2's exits with 7 once: both are retried.
  const auto r = SweepTiny(out, "--workers 2 --quiet", "MJRESCUE_SWEEP_CRASH_ONCE=1,2:7");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log1 = testing::ReadFile(out / "jobs" / "0001" / "job.log");
  EXPECT_THAT(log1, HasSubstr("MJRESCUE_SWEEP_CRASH_ONCE: job 0001 aborts (test hook)"));
  EXPECT_THAT(log1, HasSubstr("mjrescue sweep: attempt 1 died by signal 6 (Aborted); running the "
                              "job again (attempt 2 of 3)"));
  EXPECT_THAT(testing::ReadFile(out / "jobs" / "0002" / "job.log"),
              HasSubstr("attempt 1 exited with 7; running the job again"));
  ExpectReference(out);
}

TEST_F(SweepCommandTest, AWorkerOutOfRetriesLeavesItsJobUnfinished) {
  testing::TempDir dir;
  const fs::path out = dir / "n";
  const auto r = SweepTiny(out, "--retries 0 --quiet", "MJRESCUE_SWEEP_CRASH_ONCE=1");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("job 1 (seeds 1, dust 8, sensors laser+victim_sensor+odometry): "
                                  "the worker died by signal 6 (Aborted) on 1 attempt(s); see "));
  EXPECT_FALSE(fs::exists(out / "jobs" / "0001" / "result.json"));
  EXPECT_THAT(testing::ReadFile(out / "results.md"),
              HasSubstr("| 1 | 1 | 8 | laser+victim_sensor+odometry | missing | — |"));
  const auto c = testing::RunMjrescue("sweep collect " + Q(out));
  EXPECT_EQ(c.exit_code, 4) << c.output;
  EXPECT_THAT(c.output, HasSubstr("unfinished jobs (no result.json): 0001"));
  // The next invocation runs it (the hook fires once per folder) and keeps the others.
  const auto again = SweepTiny(out, "--quiet");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("3 jobs kept from before, 1 run now"));
  ExpectReference(out);
}

TEST_F(SweepCommandTest, ExitsOneAndThreeAreRecordedAndNotRetriedAndAnErrorRunsAgainNextTime) {
  testing::TempDir dir;
  const fs::path out = dir / "e";
  const auto r = SweepTiny(out, "--quiet", "MJRESCUE_SWEEP_CRASH_ONCE=2:3,3:1");
  EXPECT_EQ(r.exit_code, 4) << r.output;  // a job failed
  EXPECT_THAT(r.output, HasSubstr("4 jobs: 2 ok, 1 expectations failed, 1 error"));
  const auto two = nlohmann::json::parse(testing::ReadFile(out / "jobs" / "0002" / "result.json"));
  EXPECT_EQ(two["status"], "expectations_failed");
  const auto three =
      nlohmann::json::parse(testing::ReadFile(out / "jobs" / "0003" / "result.json"));
  EXPECT_EQ(three["status"], "error");
  EXPECT_EQ(three["message"], "MJRESCUE_SWEEP_CRASH_ONCE: job 0003 exits with 1 (test hook)");
  EXPECT_THAT(testing::ReadFile(out / "jobs" / "0003" / "job.log"), Not(HasSubstr("again")));
  EXPECT_THAT(testing::ReadFile(out / "results.csv"),
              HasSubstr("\n3,0003,2,8,laser+victim_sensor+odometry,error,"));
  // Finished jobs are kept, those whose expectations failed among them; the job that ended
  // in an error runs again (the hook fires once per folder), and expectations failed alone
  // exit 3.
  const auto again = SweepTiny(out, "--quiet");
  EXPECT_EQ(again.exit_code, 3) << again.output;
  EXPECT_THAT(again.output, HasSubstr("3 jobs kept from before, 1 run now"));
  EXPECT_EQ(nlohmann::json::parse(testing::ReadFile(out / "jobs" / "0003" / "result.json"))["status"],
            "ok");
}

TEST_F(SweepCommandTest, BadInputFailsWithFileAndLineAndWritesNothing) {
  testing::TempDir dir;
  Write(dir / "bad.yaml", "scenario: " + kPatrol + "\ngrid:\n  dust: [0, -4]\n");
  const auto bad = testing::RunMjrescue("sweep " + Q(dir / "bad.yaml") + " --out " + Q(dir / "o"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.output, "mjrescue: error: " + (dir / "bad.yaml").string() +
                            ":3:13: dust: must be within [0, 1e+06] (value '-4')\n");
  // A combination that cannot run: odometry poses without the odometry sensor.
  Write(dir / "base.yaml", testing::ReadFile(kPatrol) + "mapping: {pose: odometry}\n");
  Write(dir / "combo.yaml",
        "scenario: base.yaml\nrender: false\ngrid:\n"
        "  sensors: [[laser, victim_sensor, odometry], [laser, victim_sensor]]\n");
  const auto combo =
      testing::RunMjrescue("sweep " + Q(dir / "combo.yaml") + " --out " + Q(dir / "o"));
  EXPECT_EQ(combo.exit_code, 1);
  EXPECT_THAT(combo.output, HasSubstr("combo.yaml: job 1 (sensors laser+victim_sensor): "
                                      "jobs/0001/scenario.yaml:"));
  EXPECT_FALSE(fs::exists(dir / "o"));
  // No sweep file, or a job that is not there.
  EXPECT_EQ(testing::RunMjrescue("sweep --out " + Q(dir / "o")).exit_code, 2);
  const auto range = SweepTiny(dir / "o", "--job-index 4");
  EXPECT_EQ(range.exit_code, 1);
  EXPECT_THAT(range.output,
              HasSubstr("--job-index 4 is out of range: the sweep has 4 jobs (0 to 3)"));
  // A folder another sweep is running in (flock(1) holds its lock).
  fs::create_directories(dir / "busy");
  const auto busy =
      testing::RunShell("flock " + Q(dir / "busy" / ".sweep.lock") + " '" + MJRESCUE_BIN +
                        "' sweep " + kTiny + " --out " + Q(dir / "busy") + " --quiet");
  EXPECT_EQ(busy.exit_code, 1);
  EXPECT_THAT(busy.output, HasSubstr("another mjrescue sweep is running in this folder"));
  EXPECT_FALSE(fs::exists(dir / "busy" / "jobs" / "0000"));
  // Another sweep's folder.
  Write(dir / "other.yaml",
        "scenario: " + kPatrol + "\nrender: false\nduration_s: 1\ngrid: {seeds: [5]}\n");
  const auto other = testing::RunMjrescue("sweep " + Q(dir / "other.yaml") + " --out " + Q(Ref()));
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_THAT(other.output, HasSubstr("this folder holds another sweep"));
}

TEST_F(SweepCommandTest, AJobWhoseExpectationsFailIsFinishedAndSaysWhich) {
  testing::TempDir dir;
  // Three victims in the office: the VictimSensor cannot find 50 (run/expectations.h).
  Write(dir / "base.yaml", testing::ReadFile(kPatrol) +
                               "expectations: {victims_found: {victim_sensor: 50}, collisions: 0}\n");
  Write(dir / "s.yaml", "scenario: base.yaml\nrender: false\nduration_s: 5\ngrid: {seeds: [1]}\n");
  const auto r = testing::RunMjrescue("sweep " + Q(dir / "s.yaml") + " --out " + Q(dir / "out") +
                                      " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const auto result = nlohmann::json::parse(testing::ReadFile(dir / "out" / "jobs" / "0000" / "result.json"));
  EXPECT_EQ(result["status"], "expectations_failed");
  EXPECT_THAT(result["message"].get<std::string>(),
              HasSubstr("victims_found (victim_sensor) >= 50: measured "));
  EXPECT_THAT(result["message"].get<std::string>(), Not(HasSubstr("collisions")));
  EXPECT_TRUE(result["metrics"].is_object());
  EXPECT_THAT(testing::ReadFile(dir / "out" / "results.csv"), HasSubstr("expectations_failed"));
}

TEST_F(SweepCommandTest, EmitSlurmWritesAnArrayWhoseTasksRunOneJobEach) {
  testing::TempDir dir;
  const fs::path out = dir / "slurm";
  const auto r = SweepTiny(out, "--emit slurm");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("submit:  sbatch " + out.string() + "/sweep.sbatch"));
  EXPECT_THAT(r.output, HasSubstr("mjrescue sweep collect " + out.string()));
  const std::string script = testing::ReadFile(out / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-3\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --output=" + out.string() + "/jobs/slurm-%A_%a.out\n"));
  EXPECT_THAT(script, HasSubstr("export EGL_PLATFORM=surfaceless\n"));
  EXPECT_THAT(script, HasSubstr("exec '" + fs::canonical(MJRESCUE_BIN).string() + "' sweep '" +
                                kTiny + "' --out '" + out.string() +
                                "' --job-index \"$SLURM_ARRAY_TASK_ID\" --quiet\n"));
  EXPECT_TRUE(fs::exists(out / "sweep.json"));
  EXPECT_FALSE(fs::exists(out / "jobs" / "0000"));  // nothing ran
  // One array task, run by hand: job 2 only.
  const auto task = testing::RunShell("SLURM_ARRAY_TASK_ID=2 bash " + Q(out / "sweep.sbatch"));
  ASSERT_EQ(task.exit_code, 0) << task.output;
  EXPECT_TRUE(fs::exists(out / "jobs" / "0002" / "result.json"));
  EXPECT_FALSE(fs::exists(out / "jobs" / "0001"));
  const auto c = testing::RunMjrescue("sweep collect " + Q(out));
  EXPECT_EQ(c.exit_code, 4);
  EXPECT_THAT(c.output, HasSubstr("jobs never started (no folder): 0000, 0001, 0003"));
  // Its row is the reference's.
  const std::string csv = Reference().at("results.csv");
  const size_t at = csv.find("\n2,0002,");
  EXPECT_THAT(testing::ReadFile(out / "results.csv"),
              HasSubstr(csv.substr(at, csv.find('\n', at + 1) - at)));
}

// Enough of a Kubernetes API server for `kubectl apply --dry-run=client`: the discovery of
// batch/v1 Jobs, and no Job of any name.
class FakeKubernetesApi {
 public:
  FakeKubernetesApi() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), len) != 0 || ::listen(fd_, 16) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      ADD_FAILURE() << "cannot listen on 127.0.0.1";
      return;
    }
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { Serve(); });
  }
  ~FakeKubernetesApi() {
    ::shutdown(fd_, SHUT_RDWR);  // wakes accept()
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

 private:
  void Serve() {
    for (int c; (c = ::accept(fd_, nullptr, nullptr)) >= 0; ::close(c)) {
      std::string request;
      char buf[4096];
      for (ssize_t n;
           request.find("\r\n\r\n") == std::string::npos && (n = ::read(c, buf, sizeof buf)) > 0;)
        request.append(buf, static_cast<size_t>(n));
      const size_t start = request.find(' ') + 1;
      const std::string path = request.substr(start, request.find_first_of(" ?", start) - start);
      std::string status = "200 OK", body;
      if (path == "/api") {
        body = R"({"kind":"APIVersions","versions":["v1"],"serverAddressByClientCIDRs":[]})";
      } else if (path == "/apis") {
        body = R"({"kind":"APIGroupList","apiVersion":"v1","groups":[{"name":"batch",)"
               R"("versions":[{"groupVersion":"batch/v1","version":"v1"}],)"
               R"("preferredVersion":{"groupVersion":"batch/v1","version":"v1"}}]})";
      } else if (path == "/apis/batch/v1") {
        body = R"({"kind":"APIResourceList","apiVersion":"v1","groupVersion":"batch/v1",)"
               R"("resources":[{"name":"jobs","singularName":"job","namespaced":true,)"
               R"("kind":"Job","verbs":["create","get","list","patch","update"]}]})";
      } else if (path == "/api/v1") {
        body = R"({"kind":"APIResourceList","groupVersion":"v1","resources":[]})";
      } else {
        status = "404 Not Found";
        body = R"({"kind":"Status","apiVersion":"v1","status":"Failure","reason":"NotFound",)"
               R"("code":404})";
      }
      const std::string response =
          "HTTP/1.1 " + status +
          "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
          "\r\nConnection: close\r\n\r\n" + body;
      if (::write(c, response.data(), response.size()) < 0) continue;
    }
  }

  int fd_ = -1;
  int port_ = 0;
  std::thread thread_;
};

TEST_F(SweepCommandTest, EmitK8sWritesAnIndexedJobThatKubectlAccepts) {
  testing::TempDir dir;
  // The shared folder's root: the sweep file and the output inside it, given relative to it.
  Write(dir / "sweeps" / "tiny.yaml",
        "scenario: " + kPatrol + "\nrender: false\nduration_s: 5\ngrid: {seeds: [1, 2, 3]}\n");
  const auto r = testing::RunShell("cd " + Q(dir.path()) + " && '" + MJRESCUE_BIN +
                                   "' sweep sweeps/tiny.yaml --out runs/tiny --emit k8s "
                                   "--workers 2 --retries 5 --image reg.example/mjrescue:2 "
                                   "--pvc rescue-data");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("kubectl apply -f "));
  const fs::path manifest = dir / "runs" / "tiny" / "sweep-job.yaml";
  EXPECT_TRUE(fs::exists(dir / "runs" / "tiny" / "sweep.json"));
  EXPECT_FALSE(fs::exists(dir / "runs" / "tiny" / "jobs" / "0000"));
  const YAML::Node job = YAML::LoadFile(manifest.string());
  EXPECT_EQ(job["kind"].as<std::string>(), "Job");
  EXPECT_EQ(job["apiVersion"].as<std::string>(), "batch/v1");
  EXPECT_EQ(job["metadata"]["name"].as<std::string>(), "mjrescue-sweep-tiny");
  EXPECT_EQ(job["spec"]["completionMode"].as<std::string>(), "Indexed");
  EXPECT_EQ(job["spec"]["completions"].as<int>(), 3);
  EXPECT_EQ(job["spec"]["parallelism"].as<int>(), 2);
  EXPECT_EQ(job["spec"]["backoffLimit"].as<int>(), 5);
  const YAML::Node pod = job["spec"]["template"]["spec"];
  const YAML::Node container = pod["containers"][0];
  EXPECT_EQ(container["image"].as<std::string>(), "reg.example/mjrescue:2");
  const std::string command = container["command"][2].as<std::string>();
  EXPECT_THAT(command,
              HasSubstr("mjrescue sweep '/data/sweeps/tiny.yaml' --out '/data/runs/tiny'"));
  EXPECT_THAT(command, HasSubstr("--job-index \"$JOB_COMPLETION_INDEX\""));
  EXPECT_EQ(pod["volumes"][0]["persistentVolumeClaim"]["claimName"].as<std::string>(),
            "rescue-data");
  // Paths outside the shared folder are refused.
  const auto abs = SweepTiny(dir / "o", "--emit k8s");
  EXPECT_EQ(abs.exit_code, 1);
  EXPECT_THAT(abs.output, HasSubstr("give it relative to the shared folder's root"));

  if (testing::RunShell("command -v kubectl").exit_code != 0) {
    GTEST_SKIP() << "kubectl is not installed (apt-get install -y kubernetes-client): the "
                    "manifest's dry run is left out";
  }
  // kubectl's client dry run still asks a server what a batch/v1 Job is: a fake one answers.
  FakeKubernetesApi api;
  const auto k =
      testing::RunShell("KUBECONFIG=" + Q(dir / "no-kubeconfig") +
                        " kubectl apply --dry-run=client --validate=false --server=" + api.url() +
                        " --cache-dir=" + Q(dir / "kube-cache") + " -f " + Q(manifest));
  EXPECT_EQ(k.exit_code, 0) << k.output;
  EXPECT_THAT(k.output, HasSubstr("job.batch/mjrescue-sweep-tiny created (dry run)"));
}

}  // namespace
}  // namespace mjr
