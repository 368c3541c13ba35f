#include "run/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "common/file_io.h"
#include "common/yaml_reader.h"
#include "run/scenario_run.h"
#include "scenes/scenario.h"
#include "scenes/world.h"
#include "sensor/sensor_registry.h"
#include "sensor/vision_sensor.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The shortest text that reads back as `v` ("15", "7.5").
std::string Shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

// A path absolute and without "." or "..".
fs::path Absolute(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// The folder relative paths in `file` are taken from.
fs::path FolderOf(const std::string& file) {
  const fs::path p(file);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// A cascades list with each entry's relative `file:` made absolute against `folder`, so
// that the job's scenario, written elsewhere, still finds it.
YAML::Node AbsoluteCascadeFiles(const YAML::Node& list, const fs::path& folder) {
  YAML::Node out = YAML::Clone(list);
  for (YAML::Node entry : out) {
    if (!entry.IsMap() || !entry["file"] || !entry["file"].IsScalar()) continue;
    const fs::path f = entry["file"].Scalar();
    if (f.is_relative()) entry["file"] = Absolute(folder / f).string();
  }
  return out;
}

// A cascades entry in tables: its class, then any other key as key=value
// ("plant:min_neighbors=4"; a file by its name).
std::string CascadeLabel(const YAML::Node& entry) {
  if (entry.IsScalar()) return entry.Scalar();
  std::string label = entry["class"] ? NodeText(entry["class"]) : "?";
  for (auto it = entry.begin(); it != entry.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key == "class") continue;
    const std::string value =
        key == "file" ? fs::path(NodeText(it->second)).filename().string() : NodeText(it->second);
    label += ":" + key + "=" + value;
  }
  return label;
}

// YAML value to JSON: scalars as numbers where they read as numbers (the axes' values are
// checked before this), lists and maps element by element.
Json ToJson(const YAML::Node& n) {
  if (n.IsSequence()) {
    Json j = Json::array();
    for (const YAML::Node& e : n) j.push_back(ToJson(e));
    return j;
  }
  if (n.IsMap()) {
    Json j = Json::object();
    for (auto it = n.begin(); it != n.end(); ++it) j[it->first.Scalar()] = ToJson(it->second);
    return j;
  }
  const std::string& s = n.Scalar();
  int64_t i = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (!s.empty() && ec == std::errc() && ptr == s.data() + s.size()) return i;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (!s.empty() && end == s.c_str() + s.size()) return v;
  return s;
}

// What LoadSweep needs to know of the base scenario to check the axes against it.
struct BaseFacts {
  std::vector<std::string> sensors;  // keys of its sensors: map
  bool has_robots = false;
};

// Reads and checks one axis; `r` reads the sweep file.
SweepAxis ParseAxis(const YamlReader& r, const std::string& name, const YAML::Node& list,
                    const BaseFacts& base) {
  r.Require(list.IsSequence() && list.size() > 0, list,
            name + ": expected a non-empty list of values");
  SweepAxis axis;
  axis.name = name;
  for (const YAML::Node& v : list) {
    std::string label;
    Json json;
    if (name == "seeds") {
      const uint64_t seed = r.Uint64(v, "seeds");
      label = std::to_string(seed);
      json = seed;
    } else if (name == "worlds") {
      label = r.String(v, "worlds");
      std::vector<std::string> known;
      for (const scenes::WorldInfo& w : scenes::ListWorlds()) known.push_back(w.name);
      r.Require(std::find(known.begin(), known.end(), label) != known.end(), v,
                "worlds: unknown world (known: " + Join(known, ", ") + ")");
      json = label;
    } else if (name == "dust") {
      const double m = r.DoubleIn(v, 0, 1e6, "dust");
      r.Require(m == 0 || m >= 0.01, v,
                "dust: a visibility in metres in [0.01, 1e6], or 0 for clear air");
      label = m == 0 ? "clear" : Shortest(m);
      json = m;
    } else if (name == "resolution") {
      r.Require(v.IsSequence() && v.size() == 2, v, "resolution: expected [width, height]");
      const int64_t w = r.IntIn(v[0], 16, 4096, "resolution");
      const int64_t h = r.IntIn(v[1], 16, 4096, "resolution");
      r.Require(base.has_robots, v, "resolution: the scenario has no robots");
      label = std::to_string(w) + "x" + std::to_string(h);
      json = Json::array({w, h});
    } else if (name == "cascades") {
      r.Require(std::find(base.sensors.begin(), base.sensors.end(), "vision") != base.sensors.end(),
                v, "cascades: the scenario's sensors: has no vision sensor to give them to");
      // Read as the vision sensor reads its list, files relative to the sweep file.
      YAML::Node section(YAML::NodeType::Map);
      section["cascades"] = v;
      sensor::VisionOptions::FromYaml(r, section);
      std::vector<std::string> parts;
      for (const YAML::Node& e : v) parts.push_back(CascadeLabel(e));
      label = Join(parts, "+");
      json = ToJson(v);
    } else if (name == "sensors") {
      const std::vector<std::string> kept = r.Strings(v, "sensors");
      std::set<std::string> unique;
      for (size_t i = 0; i < kept.size(); ++i) {
        const std::string& s = kept[i];
        r.Require(sensor::FindSensorType(s) != nullptr, v[i],
                  "sensors: unknown sensor type (known: " + sensor::SensorTypeNames() + ")");
        r.Require(
            std::find(base.sensors.begin(), base.sensors.end(), s) != base.sensors.end(), v[i],
            "sensors: not in the scenario's sensors: (it has " +
                (base.sensors.empty() ? std::string("none") : Join(base.sensors, ", ")) + ")");
        r.Require(unique.insert(s).second, v[i], "sensors: given twice");
      }
      label = Join(kept, "+");
      json = kept;
    }
    r.Require(std::find(axis.labels.begin(), axis.labels.end(), label) == axis.labels.end(), v,
              name + ": the value " + label + " is given twice");
    axis.values.push_back(v);
    axis.labels.push_back(label);
    axis.json.push_back(std::move(json));
  }
  return axis;
}

// One line of a message (an exception's text may hold several).
std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n') c = ' ';
  }
  return s;
}

// Replaces every `from` in `s` by `to`.
std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); !from.empty() && at != std::string::npos;
       at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

// The test hook MJRESCUE_SWEEP_CRASH_ONCE=I[:CODE][,I[:CODE]...]: job I's worker aborts (or
// exits with CODE) before its run, once per sweep folder.
void MaybeCrashOnce(const fs::path& dir, const std::string& job_name, size_t index) {
  const char* env = std::getenv("MJRESCUE_SWEEP_CRASH_ONCE");
  if (!env || !*env) return;
  std::stringstream list(env);
  std::string item;
  while (std::getline(list, item, ',')) {
    const size_t colon = item.find(':');
    if (std::strtoull(item.substr(0, colon).c_str(), nullptr, 10) != index) continue;
    const fs::path marker = dir / "jobs" / (".crash_once_" + job_name);
    if (fs::exists(marker)) return;
    WriteFileAtomic(marker, "");
    const int code = colon == std::string::npos ? -1 : std::atoi(item.c_str() + colon + 1);
    std::fprintf(stderr, "mjrescue: error: MJRESCUE_SWEEP_CRASH_ONCE: job %s %s (test hook)\n",
                 job_name.c_str(),
                 code < 0 ? "aborts" : ("exits with " + std::to_string(code)).c_str());
    std::fflush(stderr);
    if (code < 0) std::abort();
    std::_Exit(code);
  }
}

}  // namespace

const std::vector<std::string>& SweepAxisNames() {
  static const std::vector<std::string> kNames = {"seeds",      "worlds",   "dust",
                                                  "resolution", "cascades", "sensors"};
  return kNames;
}

size_t Sweep::job_count() const {
  size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

Sweep LoadSweep(const fs::path& file) {
  const YamlReader r = YamlReader::Throwing<SweepError>(file.string());
  const YAML::Node root = r.Load("sweep file");
  if (!root.IsDefined() || root.IsNull())
    throw SweepError(file.string() + ":1:1: empty sweep file");
  r.CheckMap(root, {"scenario", "description", "duration_s", "render", "grid"},
             {"scenario", "grid"}, "sweep");
  Sweep s;
  s.file = file.string();
  s.scenario_as_written = r.String(root["scenario"], "scenario");
  const fs::path written(s.scenario_as_written);
  s.scenario = written.is_absolute() ? written : FolderOf(s.file) / written;
  if (root["description"]) s.description = r.String(root["description"], "description");
  if (root["duration_s"]) {
    const double d = r.Double(root["duration_s"], "duration_s");
    r.Require(d > 0 && d <= 86400, root["duration_s"], "duration_s must be in (0, 86400]");
    s.duration_s = d;
  }
  if (root["render"]) s.render = r.Bool(root["render"], "render");

  // The base scenario must load on its own; its errors name its own file and line.
  std::error_code ec;  // a name too long, say: not a file we can read, no exception
  r.Require(fs::is_regular_file(s.scenario, ec), root["scenario"],
            "scenario: cannot read " + s.scenario.string());
  const scenes::Scenario base = scenes::LoadScenario(s.scenario);
  s.base = YAML::Clone(base.root);
  BaseFacts facts;
  facts.has_robots = base.robots.IsSequence() && base.robots.size() > 0;
  if (base.sensors.IsMap()) {
    for (auto it = base.sensors.begin(); it != base.sensors.end(); ++it)
      facts.sensors.push_back(it->first.Scalar());
  }
  YAML::Node vision = s.base["sensors"].IsMap() ? s.base["sensors"]["vision"] : YAML::Node();
  if (vision.IsMap() && vision["cascades"].IsSequence()) {
    vision["cascades"] = AbsoluteCascadeFiles(vision["cascades"], FolderOf(base.file));
  }

  // The grid, in expansion order whatever the file's order.
  const YAML::Node grid = root["grid"];
  const std::set<std::string> names(SweepAxisNames().begin(), SweepAxisNames().end());
  r.CheckMap(grid, names, {}, "grid");
  if (grid.size() == 0)
    r.Fail(grid, "grid: needs at least one axis (" + Join(SweepAxisNames(), ", ") + ")");
  for (const std::string& name : SweepAxisNames()) {
    if (grid[name]) s.axes.push_back(ParseAxis(r, name, grid[name], facts));
  }
  return s;
}

std::vector<GridJob> ExpandSweep(const Sweep& sweep) {
  const size_t n = sweep.job_count();
  std::vector<GridJob> jobs(n);
  for (size_t i = 0; i < n; ++i) {
    jobs[i].index = i;
    jobs[i].choice.resize(sweep.axes.size());
    // Row-major: the last axis varies fastest.
    size_t rest = i;
    for (size_t a = sweep.axes.size(); a-- > 0;) {
      const size_t k = sweep.axes[a].values.size();
      jobs[i].choice[a] = rest % k;
      rest /= k;
    }
  }
  return jobs;
}

std::string JobName(size_t index, size_t job_count) {
  const size_t width =
      std::max<size_t>(4, std::to_string(job_count > 0 ? job_count - 1 : 0).size());
  std::string s = std::to_string(index);
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

Json JobAxes(const Sweep& sweep, const GridJob& job) {
  Json j = Json::object();
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    j[sweep.axes[a].name] = sweep.axes[a].json[job.choice[a]];
  return j;
}

std::string JobLabel(const Sweep& sweep, const GridJob& job) {
  std::vector<std::string> parts;
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    parts.push_back(sweep.axes[a].name + " " + sweep.axes[a].labels[job.choice[a]]);
  return "job " + std::to_string(job.index) + " (" + Join(parts, ", ") + ")";
}

std::string JobScenarioYaml(const Sweep& sweep, const GridJob& job, bool with_dust) {
  YAML::Node doc = YAML::Clone(sweep.base);
  for (size_t a = 0; a < sweep.axes.size(); ++a) {
    const SweepAxis& axis = sweep.axes[a];
    const YAML::Node& v = axis.values[job.choice[a]];
    const Json& value = axis.json[job.choice[a]];
    if (axis.name == "seeds") {
      doc["seed"] = std::to_string(value.get<uint64_t>());
    } else if (axis.name == "worlds") {
      doc["world"] = value.get<std::string>();
    } else if (axis.name == "dust") {
      if (!with_dust || value.get<double>() == 0) continue;  // clear air: no stage
      if (!doc["corruptions"].IsSequence())
        doc["corruptions"] = YAML::Node(YAML::NodeType::Sequence);
      YAML::Node stage(YAML::NodeType::Map);
      stage.SetStyle(YAML::EmitterStyle::Flow);
      stage["name"] = "depth_haze";
      stage["visibility_m"] = Shortest(value.get<double>());
      doc["corruptions"].push_back(stage);
    } else if (axis.name == "resolution") {
      for (YAML::Node robot : doc["robots"]) {
        if (!robot["camera"].IsMap()) robot["camera"] = YAML::Node(YAML::NodeType::Map);
        robot["camera"]["width"] = std::to_string(value[0].get<int64_t>());
        robot["camera"]["height"] = std::to_string(value[1].get<int64_t>());
      }
    } else if (axis.name == "cascades") {
      YAML::Node vision = doc["sensors"]["vision"];
      if (!vision.IsMap()) {
        doc["sensors"]["vision"] = YAML::Node(YAML::NodeType::Map);
        vision = doc["sensors"]["vision"];
      }
      vision["cascades"] = AbsoluteCascadeFiles(v, FolderOf(sweep.file));
    } else if (axis.name == "sensors") {
      const std::vector<std::string> kept = value.get<std::vector<std::string>>();
      auto keep = [&](const std::string& s) {
        return std::find(kept.begin(), kept.end(), s) != kept.end();
      };
      YAML::Node sensors(YAML::NodeType::Map);
      for (auto it = doc["sensors"].begin(); it != doc["sensors"].end(); ++it) {
        if (keep(it->first.Scalar())) sensors[it->first.Scalar()] = it->second;
      }
      doc["sensors"] = sensors;
      // A robot's own list keeps only those too.
      for (YAML::Node robot : doc["robots"]) {
        if (!robot["sensors"].IsSequence()) continue;
        YAML::Node list(YAML::NodeType::Sequence);
        list.SetStyle(robot["sensors"].Style());
        for (const YAML::Node& t : robot["sensors"]) {
          if (t.IsScalar() && keep(t.Scalar())) list.push_back(t.Scalar());
        }
        robot["sensors"] = list;
      }
    }
  }
  if (sweep.duration_s) doc["duration_s"] = Shortest(*sweep.duration_s);
  YAML::Emitter out;
  out << doc;
  if (!out.good())
    throw SweepError(sweep.file + ": " + JobLabel(sweep, job) + ": " + out.GetLastError());
  return "# mjrescue sweep " + fs::path(sweep.file).filename().string() + ", " +
         JobLabel(sweep, job) + " of " + std::to_string(sweep.job_count()) + ":\n# " +
         sweep.scenario_as_written + " with the job's edits.\n" + out.c_str() + "\n";
}

void ValidateSweep(const Sweep& sweep, const std::vector<GridJob>& jobs) {
  static int counter = 0;
  const fs::path tmp =
      fs::temp_directory_path() /
      ("mjrescue_sweep_check_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{tmp};
  const fs::path scenario = tmp / "scenario.yaml";
  std::set<std::string> checked;  // scenarios already checked (dust aside)
  for (const GridJob& job : jobs) {
    const std::string text = JobScenarioYaml(sweep, job, /*with_dust=*/false);
    if (!checked.insert(text).second) continue;
    WriteFileAtomic(scenario, text);
    RunRequest request;
    request.scenario = scenario;
    request.out = tmp / "out";
    request.render = sweep.render;
    // Read, build and mount as `mjrescue run` does; nothing runs and nothing is written.
    try {
      CheckScenarioFile(request);
    } catch (const std::exception& e) {
      const std::string where = "jobs/" + JobName(job.index, jobs.size()) + "/scenario.yaml";
      throw SweepError(sweep.file + ": " + JobLabel(sweep, job) + ": " +
                       ReplaceAll(OneLine(e.what()), scenario.string(), where));
    }
  }
}

std::string SweepJsonText(const Sweep& sweep, const std::vector<GridJob>& jobs) {
  Json axes = Json::array();
  for (const SweepAxis& a : sweep.axes) {
    axes.push_back({{"name", a.name}, {"values", a.json}, {"labels", a.labels}});
  }
  Json list = Json::array();
  for (const GridJob& job : jobs) {
    list.push_back({{"index", job.index},
                    {"job", JobName(job.index, jobs.size())},
                    {"axes", JobAxes(sweep, job)}});
  }
  Json j = {{"format", "mjrescue-sweep/1"},
            {"sweep", fs::path(sweep.file).filename().string()},
            {"scenario", sweep.scenario_as_written},
            {"description", sweep.description},
            {"render", sweep.render},
            {"duration_s", sweep.duration_s ? Json(*sweep.duration_s) : Json(nullptr)},
            {"axes", axes},
            {"jobs", list}};
  return j.dump(1) + "\n";
}

void WriteSweepJson(const fs::path& dir, const std::string& sweep_json) {
  const fs::path file = dir / "sweep.json";
  if (fs::exists(file)) {
    if (ReadFileBytes(file) == sweep_json) return;
    throw SweepError(file.string() +
                     ": this folder holds another sweep (its sweep.json differs from this "
                     "sweep's); give another --out, or remove the folder");
  }
  WriteFileAtomic(file, sweep_json);
}

fs::path JobDir(const fs::path& dir, const Sweep& sweep, const GridJob& job) {
  return dir / "jobs" / JobName(job.index, sweep.job_count());
}

Json SweepMetrics(const nlohmann::ordered_json& summary) {
  Json m = Json::object();
  m["simulated_s"] = summary.at("simulated_s");
  m["collisions"] = summary.at("collisions").size();
  if (!summary.contains("objects")) return m;
  for (const auto& [sensor, families] : summary["objects"].items()) {
    for (const auto& [family, t] : families.items()) {
      const std::string p = sensor + "." + family + ".";
      const bool found = t.at("found").get<int>() > 0;
      m[p + "total"] = t.at("total");
      m[p + "found"] = t.at("found");
      m[p + "in_view"] = t.at("in_view");
      m[p + "false_reports"] = t.at("false_reports");
      // A median over no victim is no number (summary.json writes 0).
      m[p + "median_range_m"] = found ? t.at("median_range_m") : Json(nullptr);
      m[p + "median_error_m"] = found ? t.at("median_error_m") : Json(nullptr);
    }
  }
  return m;
}

void WriteJobResult(const fs::path& job_dir, const Sweep& sweep, const GridJob& job,
                    const std::string& status, const std::string& message, const Json& metrics,
                    const Json& timing) {
  Json j = {{"format", "mjrescue-sweep-result/1"},
            {"index", job.index},
            {"job", JobName(job.index, sweep.job_count())},
            {"axes", JobAxes(sweep, job)},
            {"status", status}};
  if (!message.empty()) j["message"] = message;
  if (!metrics.is_null()) j["metrics"] = metrics;
  if (!timing.is_null()) j["timing"] = timing;
  WriteFileAtomic(job_dir / "result.json", j.dump(1) + "\n");
}

bool JobFinished(const fs::path& job_dir) {
  std::error_code ec;
  if (!fs::exists(job_dir / "result.json", ec)) return false;
  const Json j = Json::parse(ReadFileBytes(job_dir / "result.json"), nullptr, false);
  return j.is_object() && j.contains("status") && j["status"] != kJobError;
}

int RunSweepJob(const Sweep& sweep, const std::vector<GridJob>& jobs, size_t index,
                const fs::path& dir, const std::atomic<bool>* stop) {
  if (index >= jobs.size()) {
    throw SweepError(sweep.file + ": --job-index " + std::to_string(index) +
                     " is out of range: the sweep has " + std::to_string(jobs.size()) +
                     " jobs (0 to " + std::to_string(jobs.size() - 1) + ")");
  }
  const GridJob& job = jobs[index];
  const fs::path job_dir = JobDir(dir, sweep, job);
  if (JobFinished(job_dir)) return kSweepOk;  // finished before
  fs::create_directories(job_dir);
  // sweep.json for `collect`, when this is the first task of a cluster array to get here:
  // staged in the job's own folder, since tasks on other machines may share process ids.
  const std::string sweep_json = SweepJsonText(sweep, jobs);
  if (!fs::exists(dir / "sweep.json")) {
    WriteFileAtomic(job_dir / "sweep.json.staged", sweep_json);
    fs::rename(job_dir / "sweep.json.staged", dir / "sweep.json");
  }
  WriteSweepJson(dir, sweep_json);  // the same sweep, or an error
  // Whatever an earlier attempt left, but the log of this one.
  for (const auto& e : fs::directory_iterator(job_dir)) {
    if (e.path().filename() != "job.log") fs::remove_all(e.path());
  }
  MaybeCrashOnce(dir, JobName(job.index, jobs.size()), job.index);

  RunOutcome outcome;
  try {
    WriteFileAtomic(job_dir / "scenario.yaml", JobScenarioYaml(sweep, job));
    RunRequest request;
    request.scenario = job_dir / "scenario.yaml";
    request.scenario_name = (fs::path("jobs") / job_dir.filename() / "scenario.yaml").string();
    request.out = job_dir;
    request.render = sweep.render;
    outcome = RunScenarioFile(request, stop);
  } catch (const std::exception& e) {
    WriteJobResult(job_dir, sweep, job, kJobError, OneLine(e.what()), nullptr, nullptr);
    throw;
  }
  if (outcome.loop.interrupted) return kSweepInterrupted;
  const Json& summary = outcome.summary;  // what the run wrote to summary.json
  const Json timing = {{"wall_s", summary.at("wall_s")},
                       {"real_time_factor", summary.at("real_time_factor")}};
  // The scenario's expectations (run/expectations.h): a job that fails one is finished.
  std::string failed;
  for (const ExpectationResult& r : outcome.expectations) {
    if (r.passed) continue;
    if (!failed.empty()) failed += "; ";
    failed += r.expectation.Label() + ": " + r.detail;
  }
  if (!failed.empty()) {
    WriteJobResult(job_dir, sweep, job, kJobExpectationsFailed, failed, SweepMetrics(summary), timing);
    return kSweepExpectationsFailed;
  }
  WriteJobResult(job_dir, sweep, job, kJobOk, "", SweepMetrics(summary), timing);
  return kSweepOk;
}

}  // namespace mjr::run
