// The sweep library: sweep files and their errors, the grid's expansion, the job scenarios'
// edits, the metrics, the combined tables, the Slurm and Kubernetes files, and every shipped
// sweep file. (tests/apps/sweep_command_test.cc runs sweeps end to end.)

#include "run/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fstream>

#include "common/file_io.h"
#include "scenes/robots_config.h"
#include "scenes/scenario.h"
#include "sensor/sensor_registry.h"
#include "sensor/vision_sensor.h"
#include "tests/test_support.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource = MJRESCUE_SOURCE_DIR;
const std::string kPatrol = (kSource / "scenes" / "sweeps" / "scenarios" / "office_laser.yaml").string();

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A sweep file over the office patrol in `dir`, with `grid` as its grid's lines.
fs::path PatrolSweep(const testing::TempDir& dir, const std::string& grid,
                     const std::string& name = "s.yaml") {
  const fs::path f = dir / name;
  Write(f, "scenario: " + kPatrol + "\nrender: false\ngrid:\n" + grid);
  return f;
}

std::string Message(const fs::path& sweep) {
  try {
    LoadSweep(sweep);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepTest, ExpandsRowMajorInTheFixedAxisOrder) {
  testing::TempDir dir;
  // The file gives the axes out of order; expansion is seeds × dust × resolution × sensors.
  const Sweep s = LoadSweep(PatrolSweep(dir,
                                        "  sensors: [[laser, odometry], [victim_sensor]]\n"
                                        "  dust: [0, 15, 8]\n"
                                        "  seeds: [1, 2]\n"
                                        "  resolution: [[400, 300]]\n"));
  ASSERT_EQ(s.axes.size(), 4u);
  EXPECT_EQ(s.axes[0].name, "seeds");
  EXPECT_EQ(s.axes[1].name, "dust");
  EXPECT_EQ(s.axes[2].name, "resolution");
  EXPECT_EQ(s.axes[3].name, "sensors");
  EXPECT_EQ(s.job_count(), 2u * 3 * 1 * 2);
  const std::vector<GridJob> jobs = ExpandSweep(s);
  ASSERT_EQ(jobs.size(), 12u);
  // Job i = ((seed * 3 + dust) * 1 + resolution) * 2 + sensors.
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].index, i);
    EXPECT_EQ(jobs[i].choice, (std::vector<size_t>{i / 6, (i / 2) % 3, 0, i % 2})) << i;
  }
  EXPECT_EQ(JobAxes(s, jobs[7]).dump(),
            R"({"seeds":2,"dust":0.0,"resolution":[400,300],"sensors":["victim_sensor"]})");
  EXPECT_EQ(JobLabel(s, jobs[7]),
            "job 7 (seeds 2, dust clear, resolution 400x300, sensors victim_sensor)");
  EXPECT_EQ(JobLabel(s, jobs[3]),
            "job 3 (seeds 1, dust 15, resolution 400x300, sensors victim_sensor)");
  EXPECT_EQ(JobName(7, 12), "0007");
  EXPECT_EQ(JobName(7, 10001), "00007");
  EXPECT_EQ(JobName(10000, 10001), "10000");
}

TEST(SweepTest, JobScenariosCarryTheEdits) {
  testing::TempDir dir;
  // A base with a vision sensor, a cascade file next to it and a robot with its own list.
  fs::copy_file(kSource / "training" / "models" / "face_frontal.xml", dir / "base_face.xml");
  fs::copy_file(kSource / "training" / "models" / "face_lying.xml", dir / "sweep_face.xml");
  Write(dir / "scenarios" / "base.yaml",
        "world: office\nseed: 7\nrobots:\n"
        "  - name: p1\n    start: {x: -9, y: -1.5}\n    camera: {hfov_deg: 50}\n"
        "    sensors: [camera, vision, laser, odometry]\n"
        "  - name: p2\n    start: {x: -9, y: 0}\n"
        "sensors:\n  camera: {rate_hz: 5}\n"
        "  vision: {cascades: [{class: face, file: ../base_face.xml}]}\n"
        "  laser: {}\n  odometry: {}\n"
        "corruptions: [{name: gaussian_noise, severity: 1}]\n");
  Write(dir / "s.yaml",
        "scenario: scenarios/base.yaml\nduration_s: 7.5\ngrid:\n  seeds: [3]\n"
        "  worlds: [warehouse]\n  dust: [0, 12.5]\n  resolution: [[640, 480]]\n"
        "  cascades: [[face_frontal, {class: lying, file: sweep_face.xml}]]\n"
        "  sensors: [[camera, vision, odometry]]\n");
  const Sweep s = LoadSweep(dir / "s.yaml");
  const std::vector<GridJob> jobs = ExpandSweep(s);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(s.axes[4].labels[0], "face_frontal+lying:file=sweep_face.xml");

  const std::string clear = JobScenarioYaml(s, jobs[0]);
  const std::string dusty = JobScenarioYaml(s, jobs[1]);
  EXPECT_THAT(clear, HasSubstr("# mjrescue sweep s.yaml, job 0 (seeds 3, worlds warehouse, "
                               "dust clear, resolution 640x480, cascades "
                               "face_frontal+lying:file=sweep_face.xml, sensors "
                               "camera+vision+odometry) of 2:\n# scenarios/base.yaml with the "
                               "job's edits.\n"));
  const scenes::Scenario sc = scenes::ParseScenario(dusty, (dir / "job.yaml").string());
  EXPECT_EQ(sc.seed, 3u);
  EXPECT_EQ(sc.world, "warehouse");
  EXPECT_EQ(sc.duration_s, 7.5);
  // The scenario's own stage, then the haze.
  ASSERT_EQ(sc.corruptions.size(), 2u);
  EXPECT_EQ(sc.corruptions[1]["name"].Scalar(), "depth_haze");
  EXPECT_EQ(sc.corruptions[1]["visibility_m"].Scalar(), "12.5");
  EXPECT_EQ(scenes::ParseScenario(clear, "clear.yaml").corruptions.size(), 1u);
  // Every robot's camera; the other camera keys kept.
  const auto robots = scenes::ParseRobots(sc.robots, sc.file);
  ASSERT_EQ(robots.size(), 2u);
  for (const auto& r : robots) {
    EXPECT_EQ(r.camera.width, 640);
    EXPECT_EQ(r.camera.height, 480);
  }
  EXPECT_EQ(robots[0].camera.hfov_deg, 50);
  // The sensors kept, in the section and in the robot's own list.
  EXPECT_EQ(*robots[0].sensors, (std::vector<std::string>{"camera", "vision", "odometry"}));
  const sensor::SensorSettings settings = sensor::ParseSensors(sc.sensors, sc.file);
  EXPECT_TRUE(settings.Has("camera") && settings.Has("vision") && settings.Has("odometry"));
  EXPECT_FALSE(settings.Has("laser"));
  // The cascades, files made absolute: the job's scenario lives elsewhere.
  const auto vision = settings.Get<sensor::VisionOptions>("vision");
  ASSERT_EQ(vision.cascades.size(), 2u);
  EXPECT_EQ(vision.cascades[0].cls, "face_frontal");
  EXPECT_EQ(vision.cascades[1].file, fs::absolute(dir / "sweep_face.xml").lexically_normal());
  // The base's own relative cascade file, absolute too.
  const Sweep base_only = [&] {
    Write(dir / "b.yaml", "scenario: scenarios/base.yaml\ngrid:\n  seeds: [1]\n");
    return LoadSweep(dir / "b.yaml");
  }();
  const std::string base_text = JobScenarioYaml(base_only, ExpandSweep(base_only)[0]);
  EXPECT_THAT(base_text,
              HasSubstr(fs::absolute(dir / "base_face.xml").lexically_normal().string()));
  // The same job gives the same text.
  EXPECT_EQ(JobScenarioYaml(s, jobs[1]), dusty);
}

TEST(SweepTest, BadSweepFilesNameFileLineAndTheValue) {
  testing::TempDir dir;
  const std::string grid_head = "scenario: " + kPatrol + "\ngrid:\n";  // grid lines from 3
  const struct {
    std::string text, where, message;
  } cases[] = {
      {"scenario: " + kPatrol + "\nrender: maybe\ngrid: {seeds: [1]}\n", ":2:9:", "'maybe'"},
      {"scenario: " + kPatrol + "\ngrids: {seeds: [1]}\n", ":2:1:", "unknown key 'grids'"},
      {"grid: {seeds: [1]}\n", ":1:1:", "missing required key 'scenario'"},
      {"scenario: nowhere.yaml\ngrid: {seeds: [1]}\n", ":1:11:", "cannot read"},
      {grid_head + "  seed: [1]\n", ":3:3:", "unknown key 'seed'"},
      {grid_head + "  dust: []\n", ":3:9:", "non-empty list"},
      {grid_head + "  dust: 15\n", ":3:9:", "non-empty list"},
      {grid_head + "  dust: [0, -4]\n", ":3:13:", "(value '-4')"},
      {grid_head + "  dust: [0.001]\n", ":3:10:", "0 for clear air (value '0.001')"},
      {grid_head + "  dust: [8, 15, 8]\n", ":3:17:", "the value 8 is given twice"},
      {grid_head + "  seeds: [1, -3]\n", ":3:14:", "expected an unsigned integer (value '-3')"},
      {grid_head + "  worlds: [office, atlantis]\n", ":3:20:", "unknown world"},
      {grid_head + "  resolution: [[400, 300], [8, 300]]\n", ":3:29:", "(value '8')"},
      {grid_head + "  resolution: [[400, 300, 1]]\n", ":3:16:", "[width, height]"},
      {grid_head + "  sensors: [[laser, sonar]]\n", ":3:21:",
       "sensors: unknown sensor type (known: camera, vision, laser, victim_sensor, odometry) "
       "(value 'sonar')"},
      {grid_head + "  sensors: [[laser, vision]]\n", ":3:21:",
       "sensors: not in the scenario's sensors: (it has camera, laser, victim_sensor, "
       "odometry) (value 'vision')"},
      {grid_head + "  sensors: [[laser, laser]]\n", ":3:21:", "given twice (value 'laser')"},
      {grid_head + "  cascades: [[face_frontal]]\n", ":3:14:", "has no vision sensor"},
      {grid_head + "  grid: {}\n", ":3:3:", "unknown key 'grid'"},
      {"scenario: " + kPatrol + "\ngrid: {}\n", ":2:7:", "needs at least one axis"},
  };
  for (const auto& c : cases) {
    const fs::path f = dir / "bad.yaml";
    Write(f, c.text);
    const std::string m = Message(f);
    EXPECT_THAT(m, HasSubstr(f.string() + c.where)) << c.text;
    EXPECT_THAT(m, HasSubstr(c.message)) << c.text;
  }
  // A cascade the vision sensor cannot load fails at its entry in the sweep file.
  Write(dir / "base.yaml",
        "world: office\nseed: 7\nworld_options: {layout: open_plan}\n"
        "robots: [{name: p1, start: {x: -9, y: -1.5}}]\n"
        "sensors: {camera: {}, vision: {}}\n");
  Write(dir / "bad.yaml", "scenario: base.yaml\ngrid:\n  cascades: [[face_frontal], [cat]]\n");
  EXPECT_THAT(Message(dir / "bad.yaml"),
              HasSubstr((dir / "bad.yaml").string() + ":3:31: 'cat' is not a shipped cascade"));
  // An error in the base scenario names the scenario's own file and line.
  Write(dir / "base.yaml", "world: office\nseed: -1\n");
  Write(dir / "bad.yaml", "scenario: base.yaml\ngrid: {seeds: [1]}\n");
  EXPECT_THAT(Message(dir / "bad.yaml"), HasSubstr((dir / "base.yaml").string() + ":2:7:"));
}

TEST(SweepTest, AnInvalidCombinationNamesTheJobAndItsAxisValues) {
  testing::TempDir dir;
  // Odometry poses need the odometry sensor, which the second sensor set drops.
  Write(dir / "base.yaml", testing::ReadFile(kPatrol) + "mapping: {pose: odometry}\n");
  Write(dir / "s.yaml",
        "scenario: base.yaml\nrender: false\ngrid:\n  seeds: [1]\n"
        "  sensors: [[laser, victim_sensor, odometry], [laser, victim_sensor]]\n");
  const Sweep s = LoadSweep(dir / "s.yaml");
  try {
    ValidateSweep(s, ExpandSweep(s));
    FAIL() << "no error";
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "s.yaml").string() +
                                    ": job 1 (seeds 1, sensors laser+victim_sensor): "
                                    "jobs/0001/scenario.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("needs the odometry sensor on robot 'p1'"));
  }
  // The first set alone is fine.
  Write(dir / "ok.yaml", "scenario: base.yaml\nrender: false\ngrid:\n  seeds: [1, 2]\n");
  const Sweep ok = LoadSweep(dir / "ok.yaml");
  EXPECT_NO_THROW(ValidateSweep(ok, ExpandSweep(ok)));
}

TEST(SweepTest, MetricsComeFromTheSummaryWithoutWallClock) {
  const nlohmann::ordered_json summary = nlohmann::ordered_json::parse(R"({
    "simulated_s": 30.0, "wall_s": 1.5, "real_time_factor": 20.0,
    "collisions": [{"t": 3.0}, {"t": 4.0}],
    "objects": {"vision": {"victims": {"total": 5, "in_view": 3, "found": 2, "found_in_view": 2,
                                       "false_reports": 1, "median_range_m": 3.2,
                                       "median_error_m": 0.3, "median_point_error_m": 0.4},
                           "chairs": {"total": 4, "in_view": 0, "found": 0, "found_in_view": 0,
                                      "false_reports": 2, "median_range_m": 0.0,
                                      "median_error_m": 0.0, "median_point_error_m": 0.0}}}})");
  // Medians over no object found are null, not the summary's 0.
  EXPECT_EQ(SweepMetrics(summary).dump(),
            R"({"simulated_s":30.0,"collisions":2,)"
            R"("vision.victims.total":5,"vision.victims.found":2,"vision.victims.in_view":3,)"
            R"("vision.victims.false_reports":1,"vision.victims.median_range_m":3.2,)"
            R"("vision.victims.median_error_m":0.3,)"
            R"("vision.chairs.total":4,"vision.chairs.found":0,"vision.chairs.in_view":0,)"
            R"("vision.chairs.false_reports":2,"vision.chairs.median_range_m":null,)"
            R"("vision.chairs.median_error_m":null})");
}

// A finished job's result with the VictimSensor's victims `found` of 3.
nlohmann::ordered_json FakeMetrics(int found, double range) {
  nlohmann::ordered_json m = {{"simulated_s", 30.0},
                              {"collisions", 0},
                              {"victim_sensor.victims.total", 3},
                              {"victim_sensor.victims.found", found},
                              {"victim_sensor.victims.in_view", 0},
                              {"victim_sensor.victims.false_reports", 0}};
  m["victim_sensor.victims.median_range_m"] = found ? nlohmann::ordered_json(range) : nullptr;
  m["victim_sensor.victims.median_error_m"] = found ? nlohmann::ordered_json(0.125) : nullptr;
  return m;
}

TEST(SweepTest, CollectWritesOneRowPerJobInIndexOrder) {
  testing::TempDir dir;
  const Sweep s = LoadSweep(PatrolSweep(dir,
                                        "  seeds: [1, 2]\n  dust: [0, 8]\n"
                                        "  sensors: [[laser, victim_sensor]]\n"));
  const std::vector<GridJob> jobs = ExpandSweep(s);
  const fs::path out = dir / "out";
  WriteSweepJson(out, SweepJsonText(s, jobs));
  // Finished in another order than the index's; job 1 never started.
  WriteJobResult(JobDir(out, s, jobs[3]), s, jobs[3], kJobError, "a, \"bad\" thing", nullptr,
                 nullptr);
  WriteJobResult(JobDir(out, s, jobs[0]), s, jobs[0], kJobOk, "", FakeMetrics(1, 4.25),
                 {{"wall_s", 2.0}, {"real_time_factor", 15.0}});
  WriteJobResult(JobDir(out, s, jobs[2]), s, jobs[2], kJobOk, "", FakeMetrics(0, 0),
                 {{"wall_s", 3.0}, {"real_time_factor", 10.0}});
  const SweepCollection c = CollectSweep(out);
  EXPECT_EQ(c.jobs, 4u);
  EXPECT_EQ(c.ok, 2u);
  EXPECT_EQ(c.errors, 1u);
  EXPECT_EQ(c.missing, std::vector<std::string>{"0001"});
  EXPECT_TRUE(c.unfinished.empty());
  EXPECT_EQ(c.exit_code(), kSweepIncomplete);
  const std::string vs = "victim_sensor.victims.";
  EXPECT_EQ(testing::ReadFile(out / "results.csv"),
            "index,job,seeds,dust,sensors,status,simulated_s,collisions," + vs + "total," + vs +
                "found," + vs + "in_view," + vs + "false_reports," + vs + "median_range_m," + vs +
                "median_error_m,message\n"
                "0,0000,1,clear,laser+victim_sensor,ok,30,0,3,1,0,0,4.25,0.125,\n"
                "1,0001,1,8,laser+victim_sensor,missing,,,,,,,,,\n"
                "2,0002,2,clear,laser+victim_sensor,ok,30,0,3,0,0,0,,,\n"
                "3,0003,2,8,laser+victim_sensor,error,,,,,,,,,\"a, \"\"bad\"\" thing\"\n");
  const std::string md = testing::ReadFile(out / "results.md");
  EXPECT_THAT(md, HasSubstr("4 jobs (2 ok, 1 error, 1 missing)"));
  EXPECT_THAT(md,
              HasSubstr("| 0 | 1 | clear | laser+victim_sensor | ok | 30 | 0 | 1 of 3 | 0 | "
                        "0 | 4.25 | 0.125 |\n| 1 | 1 | 8 | laser+victim_sensor | missing | — |"));
  EXPECT_THAT(md, HasSubstr("- job 3: a, \"bad\" thing\n"));
  EXPECT_EQ(testing::ReadFile(out / "timing.csv"),
            "index,job,status,wall_s,real_time_factor\n0,0000,ok,2,15\n1,0001,missing,,\n"
            "2,0002,ok,3,10\n3,0003,error,,\n");
  // Plots for the axes of more than one value only.
  EXPECT_TRUE(fs::exists(out / "plots" / "victims_found_vs_seeds.png"));
  EXPECT_TRUE(fs::exists(out / "plots" / "median_range_m_vs_dust.png"));
  EXPECT_FALSE(fs::exists(out / "plots" / "victims_found_vs_sensors.png"));
  EXPECT_EQ(testing::CountFiles(out / "plots"), 10);
  // Collecting again gives the same bytes.
  const std::string png = testing::ReadFile(out / "plots" / "victims_found_vs_seeds.png");
  CollectSweep(out);
  EXPECT_EQ(testing::ReadFile(out / "results.md"), md);
  EXPECT_EQ(testing::ReadFile(out / "plots" / "victims_found_vs_seeds.png"), png);
  // A folder of another sweep is refused.
  const Sweep other = LoadSweep(PatrolSweep(dir, "  seeds: [1, 3]\n", "other.yaml"));
  EXPECT_THROW(WriteSweepJson(out, SweepJsonText(other, ExpandSweep(other))), SweepError);
  EXPECT_THROW(CollectSweep(dir / "nowhere"), SweepError);
}

// What sweep collect reads from a shared folder may have been edited: an axis listed twice
// (its charts were staged twice, found by sweep_results_fuzz) or a name that is not an
// axis (a slash in it would name a chart outside the folder) is refused by name.
TEST(SweepTest, CollectRefusesAxesThatAreNotTheSweepsOwn) {
  testing::TempDir dir;
  const Sweep s = LoadSweep(PatrolSweep(dir, "  seeds: [1, 2]\n  dust: [0, 8]\n"));
  const fs::path out = dir / "out";
  const std::string text = SweepJsonText(s, ExpandSweep(s));
  const auto refusal = [&](const std::string& from, const std::string& to) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    for (auto& axis : j["axes"]) {
      if (axis["name"] == from) axis["name"] = to;
    }
    for (auto& job : j["jobs"]) {
      job["axes"][to] = job["axes"][from];
    }
    fs::remove_all(out);
    WriteFileAtomic(out / "sweep.json", j.dump(1));
    try {
      CollectSweep(out);
    } catch (const SweepError& e) {
      EXPECT_FALSE(fs::exists(out / "results.csv"));
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (out / "sweep.json").string();
  EXPECT_EQ(refusal("dust", "seeds"), file + ": axis seeds listed twice");
  EXPECT_EQ(refusal("dust", "../../dust"), file + ": unknown axis '../../dust'");
  EXPECT_FALSE(fs::exists(dir / "plots"));
}

TEST(SweepTest, SlurmScriptRunsOneJobPerArrayTask) {
  const std::string script = SlurmScript("mjrescue-office", 6, "/opt/mj rescue/mjrescue",
                                         "/data/sweeps/office.yaml", "/data/runs/office");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-5\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --job-name=mjrescue-office\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --output=/data/runs/office/jobs/slurm-%A_%a.out\n"));
  EXPECT_THAT(script, HasSubstr("export EGL_PLATFORM=surfaceless\n"));
  EXPECT_THAT(script, HasSubstr("exec '/opt/mj rescue/mjrescue' sweep '/data/sweeps/office.yaml' "
                                "--out '/data/runs/office' --job-index \"$SLURM_ARRAY_TASK_ID\" "
                                "--quiet\n"));
  testing::TempDir dir;
  Write(dir / "s.sbatch", script);
  const auto r = testing::RunShell("bash -n '" + (dir / "s.sbatch").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THROW(SlurmScript("x", 2, "/bin/mjrescue", "/s.yaml", "/my runs"), SweepError);
}

TEST(SweepTest, KubernetesJobIsAnIndexedJobOverTheSharedFolder) {
  KubernetesJobOptions o;
  o.name = KubernetesName("mjrescue-sweep-Office_Dust seeds");
  o.image = "registry.example/mjrescue:1.2";
  o.pvc = "rescue-data";
  o.sweep_file = "sweeps/office.yaml";
  o.dir = "runs/./office";
  o.completions = 6;
  o.parallelism = 3;
  o.backoff_limit = 4;
  EXPECT_EQ(o.name, "mjrescue-sweep-office-dust-seeds");
  const YAML::Node job = YAML::Load(KubernetesJob(o));
  EXPECT_EQ(job["apiVersion"].as<std::string>(), "batch/v1");
  EXPECT_EQ(job["kind"].as<std::string>(), "Job");
  EXPECT_EQ(job["metadata"]["name"].as<std::string>(), o.name);
  const YAML::Node spec = job["spec"];
  EXPECT_EQ(spec["completionMode"].as<std::string>(), "Indexed");
  EXPECT_EQ(spec["completions"].as<int>(), 6);
  EXPECT_EQ(spec["parallelism"].as<int>(), 3);
  EXPECT_EQ(spec["backoffLimit"].as<int>(), 4);
  const YAML::Node pod = spec["template"]["spec"];
  EXPECT_EQ(pod["restartPolicy"].as<std::string>(), "Never");
  const YAML::Node c = pod["containers"][0];
  EXPECT_EQ(c["image"].as<std::string>(), "registry.example/mjrescue:1.2");
  ASSERT_EQ(c["command"].size(), 3u);
  EXPECT_EQ(c["command"][0].as<std::string>(), "sh");
  EXPECT_EQ(c["command"][1].as<std::string>(), "-c");
  const std::string command = c["command"][2].as<std::string>();
  EXPECT_THAT(command, HasSubstr("mjrescue sweep '/data/sweeps/office.yaml' --out "
                                 "'/data/runs/office' --job-index \"$JOB_COMPLETION_INDEX\""));
  EXPECT_EQ(c["volumeMounts"][0]["mountPath"].as<std::string>(), "/data");
  EXPECT_EQ(c["env"][0]["name"].as<std::string>(), "EGL_PLATFORM");
  EXPECT_EQ(pod["volumes"][0]["name"].as<std::string>(),
            c["volumeMounts"][0]["name"].as<std::string>());
  EXPECT_EQ(pod["volumes"][0]["persistentVolumeClaim"]["claimName"].as<std::string>(),
            "rescue-data");
  // Paths that are not inside the shared folder are refused.
  o.dir = "/abs/runs";
  EXPECT_THROW(KubernetesJob(o), SweepError);
  o.dir = "../runs";
  EXPECT_THROW(KubernetesJob(o), SweepError);
  EXPECT_EQ(KubernetesName("--"), "mjrescue-sweep");
  EXPECT_EQ(KubernetesName(std::string(80, 'a')).size(), 63u);
}

TEST(ShippedSweepsTest, EveryShippedSweepLoadsAndEveryJobScenarioParses) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kSource / "scenes" / "sweeps")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 2u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Sweep s = LoadSweep(f);
    const std::vector<GridJob> jobs = ExpandSweep(s);
    for (const GridJob& job : jobs) {
      EXPECT_NO_THROW(scenes::ParseScenario(JobScenarioYaml(s, job), f.string()));
    }
    // Read, built and mounted as each job's run would be.
    EXPECT_NO_THROW(ValidateSweep(s, jobs));
  }
}

}  // namespace
}  // namespace mjr::run
