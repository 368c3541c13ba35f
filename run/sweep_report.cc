// The combined outputs of a sweep (run/sweep.h, CollectSweep): results.csv and results.md
// (one row per job), plots/<metric>_vs_<axis>.png and timing.csv, made from DIR/sweep.json
// and the jobs' result.json files only.

#include <plplot/plplot.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "common/file_io.h"
#include "common/png.h"
#include "run/plot_panel.h"
#include "run/sweep.h"
#include "training/eval/mem_plot.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kPlotWidth = 720, kPlotHeight = 440;  // pixels

// An axis as sweep.json gives it.
struct AxisInfo {
  std::string name;
  Json values;
  std::vector<std::string> labels;
};

// A job as sweep.json and its result.json give it.
struct JobRow {
  std::string job;
  std::vector<size_t> choice;  // per axis, the index of its value
  std::string status;          // result.json's, or "missing"
  std::string message;
  Json metrics = Json::object(), timing = Json::object();
};

// The sensors of the tables, in their order, and their names there.
const std::vector<std::pair<std::string, std::string>>& KnownSensors() {
  static const std::vector<std::pair<std::string, std::string>> kSensors = {
      {"vision", "vision"}, {"victim_sensor", "VictimSensor"}};
  return kSensors;
}

// A metric of the plots: the key's field in the victims family, the file stem, the title,
// the y axis.
struct PlotMetric {
  const char* field;
  const char* stem;
  const char* title;
  const char* unit;
};

constexpr PlotMetric kPlotMetrics[] = {
    {"found", "victims_found", "Victims found", "victims"},
    {"in_view", "victims_in_view", "Victims in view", "victims"},
    {"false_reports", "false_reports", "False reports", "reports"},
    {"median_range_m", "median_range_m", "First-detection range (median)", "m"},
    {"median_error_m", "median_error_m", "Position error (median)", "m"},
};

Json ReadJson(const fs::path& file) {
  try {
    return Json::parse(ReadFileBytes(file));
  } catch (const Json::exception& e) {
    throw SweepError(file.string() + ": not JSON (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    throw SweepError(e.what());
  }
}

// A value in the tables: integers as integers, other numbers with six significant digits,
// null as `none`.
std::string Cell(const Json& v, const std::string& none) {
  if (v.is_null()) return none;
  if (v.is_number_integer()) return v.dump();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += CsvField(cells[i]);
  }
  return line + "\n";
}

std::string MarkdownRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& c : cells) {
    row += ' ';
    row += c;
    row += " |";
  }
  return row + "\n";
}

// Every metric key of the finished jobs, in the order the jobs (by index) first give them.
std::vector<std::string> MetricKeys(const std::vector<JobRow>& rows) {
  std::vector<std::string> keys;
  for (const JobRow& r : rows) {
    for (const auto& [key, value] : r.metrics.items()) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
  }
  return keys;
}

// The sensors with a victims family in some job, known ones first.
std::vector<std::pair<std::string, std::string>> TableSensors(
    const std::vector<std::string>& keys) {
  std::vector<std::pair<std::string, std::string>> out;
  auto has = [&](const std::string& s) {
    return std::find(keys.begin(), keys.end(), s + ".victims.found") != keys.end();
  };
  for (const auto& known : KnownSensors()) {
    if (has(known.first)) out.push_back(known);
  }
  for (const std::string& k : keys) {
    const std::string suffix = ".victims.found";
    if (k.size() <= suffix.size() || k.compare(k.size() - suffix.size(), suffix.size(), suffix))
      continue;
    const std::string s = k.substr(0, k.size() - suffix.size());
    if (std::none_of(out.begin(), out.end(), [&](const auto& p) { return p.first == s; }))
      out.push_back({s, s});
  }
  return out;
}

Json Metric(const JobRow& r, const std::string& key) {
  return r.metrics.contains(key) ? r.metrics[key] : Json(nullptr);
}

std::string ResultsCsv(const std::vector<AxisInfo>& axes, const std::vector<JobRow>& rows) {
  const std::vector<std::string> keys = MetricKeys(rows);
  std::vector<std::string> head = {"index", "job"};
  for (const AxisInfo& a : axes) head.push_back(a.name);
  head.push_back("status");
  head.insert(head.end(), keys.begin(), keys.end());
  head.push_back("message");
  std::string csv = CsvLine(head);
  for (size_t i = 0; i < rows.size(); ++i) {
    const JobRow& r = rows[i];
    std::vector<std::string> cells = {std::to_string(i), r.job};
    for (size_t a = 0; a < axes.size(); ++a) cells.push_back(axes[a].labels[r.choice[a]]);
    cells.push_back(r.status);
    for (const std::string& k : keys) cells.push_back(Cell(Metric(r, k), ""));
    cells.push_back(r.message);
    csv += CsvLine(cells);
  }
  return csv;
}

std::string ResultsMarkdown(const Json& sweep, const std::vector<AxisInfo>& axes,
                            const std::vector<JobRow>& rows, const SweepCollection& c) {
  const std::vector<std::string> keys = MetricKeys(rows);
  const auto sensors = TableSensors(keys);
  std::vector<std::string> axis_names;
  for (const AxisInfo& a : axes) axis_names.push_back(a.name);
  std::string grid;
  for (const std::string& n : axis_names) {
    if (!grid.empty()) grid += " × ";
    grid += n;
  }
  std::string counts = std::to_string(c.ok) + " ok";
  if (c.expectations_failed)
    counts += ", " + std::to_string(c.expectations_failed) + " expectations failed";
  if (c.errors) counts += ", " + std::to_string(c.errors) + " error";
  const size_t missing = c.missing.size() + c.unfinished.size();
  if (missing) counts += ", " + std::to_string(missing) + " missing";
  std::string md = "# Sweep " + sweep.value("sweep", std::string()) + "\n\n";
  if (!sweep.value("description", std::string()).empty())
    md += sweep["description"].get<std::string>() + "\n\n";
  md += "Scenario `" + sweep.value("scenario", std::string()) + "` over " + grid + ": " +
        std::to_string(rows.size()) + " jobs (" + counts + ")" +
        (sweep.value("render", true) ? "" : ", without rendering") +
        ". Per sensor: victims found of those placed, victims in view (camera frames showing "
        "the head), false reports, and over the victims found the median range of the first "
        "confirmed detection and the median final position error, in metres. results.csv "
        "holds every family of every sensor.\n\n";
  std::vector<std::string> head = {"job"}, rule = {"---:"};
  for (const std::string& n : axis_names) {
    head.push_back(n);
    rule.push_back("---");
  }
  head.insert(head.end(), {"status", "simulated s", "collisions"});
  rule.insert(rule.end(), {"---", "---:", "---:"});
  for (const auto& [key, name] : sensors) {
    for (const char* what : {" found", " in view", " false", " range", " error"}) {
      head.push_back(name + what);
      rule.push_back("---:");
    }
  }
  md += MarkdownRow(head) + MarkdownRow(rule);
  for (size_t i = 0; i < rows.size(); ++i) {
    const JobRow& r = rows[i];
    std::vector<std::string> cells = {std::to_string(i)};
    for (size_t a = 0; a < axes.size(); ++a) cells.push_back(axes[a].labels[r.choice[a]]);
    cells.insert(cells.end(), {r.status, Cell(Metric(r, "simulated_s"), "—"),
                               Cell(Metric(r, "collisions"), "—")});
    for (const auto& [key, name] : sensors) {
      const std::string p = key + ".victims.";
      const Json found = Metric(r, p + "found");
      cells.push_back(
          found.is_null() ? "—" : Cell(found, "—") + " of " + Cell(Metric(r, p + "total"), "—"));
      for (const char* field : {"in_view", "false_reports", "median_range_m", "median_error_m"})
        cells.push_back(Cell(Metric(r, p + field), "—"));
    }
    md += MarkdownRow(cells);
  }
  std::string notes;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].message.empty())
      notes += "- job " + std::to_string(i) + ": " + rows[i].message + "\n";
  }
  if (!notes.empty()) md += "\n" + notes;
  return md;
}

std::string TimingCsv(const std::vector<JobRow>& rows) {
  std::string csv = "index,job,status,wall_s,real_time_factor\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const JobRow& r = rows[i];
    csv += CsvLine(
        {std::to_string(i), r.job, r.status,
         Cell(r.timing.contains("wall_s") ? r.timing["wall_s"] : Json(nullptr), ""),
         Cell(r.timing.contains("real_time_factor") ? r.timing["real_time_factor"] : Json(nullptr),
              "")});
  }
  return csv;
}

// One chart: the metric's mean over the other axes at each value of axis `a`, a series per
// sensor.
std::string PlotPng(const std::vector<AxisInfo>& axes, size_t a, const std::vector<JobRow>& rows,
                    const PlotMetric& metric) {
  const std::vector<std::string> keys = MetricKeys(rows);
  const AxisInfo& axis = axes[a];
  const size_t k = axis.labels.size();
  std::vector<Series> series;
  double y_max = 0;
  for (const auto& [key, name] : TableSensors(keys)) {
    Series s;
    s.name = name;
    for (size_t v = 0; v < k; ++v) {
      double sum = 0;
      int n = 0;
      for (const JobRow& r : rows) {
        const Json m = Metric(r, key + ".victims." + metric.field);
        if (r.choice[a] != v || !m.is_number()) continue;
        sum += m.get<double>();
        ++n;
      }
      s.x.push_back(static_cast<double>(v));
      s.y.push_back(n ? std::optional<double>(sum / n) : std::nullopt);
      if (n) y_max = std::max(y_max, sum / n);
    }
    series.push_back(std::move(s));
  }
  training::MemPlot plot(kPlotWidth, kPlotHeight);
  pladv(0);
  DrawPanel(
      {0.12, 0.96, 0.16, 0.88, std::string(metric.title) + ", mean over the other axes", axis.name,
       metric.unit, -0.5, static_cast<double>(k) - 0.5, 0, std::max(1.0, 1.3 * y_max), false,
       PL_POSITION_RIGHT | PL_POSITION_TOP, false, axis.labels},
      series);
  return EncodePng(plot.Bgr());
}

}  // namespace

int SweepCollection::exit_code() const {
  if (errors > 0 || !unfinished.empty() || !missing.empty()) return kSweepIncomplete;
  return expectations_failed > 0 ? kSweepExpectationsFailed : kSweepOk;
}

SweepCollection CollectSweep(const fs::path& dir) {
  const fs::path sweep_file = dir / "sweep.json";
  if (!fs::exists(sweep_file)) {
    throw SweepError(sweep_file.string() +
                     ": missing; not a sweep folder (mjrescue sweep writes it before any job)");
  }
  const Json sweep = ReadJson(sweep_file);
  std::vector<AxisInfo> axes;
  std::vector<JobRow> rows;
  SweepCollection c;
  try {
    if (sweep.at("format") != "mjrescue-sweep/1")
      throw SweepError(sweep_file.string() + ": unknown format");
    for (const Json& a : sweep.at("axes")) {
      axes.push_back({a.at("name").get<std::string>(), a.at("values"),
                      a.at("labels").get<std::vector<std::string>>()});
      const AxisInfo& axis = axes.back();
      // A known axis, once: its name is part of a chart's file name (an axis listed twice
      // staged one chart twice; a name with a slash would have led out of the folder).
      const std::vector<std::string>& known = SweepAxisNames();
      if (std::find(known.begin(), known.end(), axis.name) == known.end()) {
        throw SweepError(sweep_file.string() + ": unknown axis '" + axis.name + "'");
      }
      if (std::count_if(axes.begin(), axes.end(),
                        [&](const AxisInfo& o) { return o.name == axis.name; }) > 1) {
        throw SweepError(sweep_file.string() + ": axis " + axis.name + " listed twice");
      }
      // One label per value: the tables print a job's value by its label (an axis with
      // fewer labels read past their end; found by tests/fuzz/sweep_results_fuzz).
      if (!axis.values.is_array() || axis.values.size() != axis.labels.size()) {
        throw SweepError(sweep_file.string() + ": axis " + axis.name + ": " +
                         std::to_string(axis.values.is_array() ? axis.values.size() : 0) +
                         " values but " + std::to_string(axis.labels.size()) + " labels");
      }
    }
    for (const Json& j : sweep.at("jobs")) {
      JobRow r;
      r.job = j.at("job").get<std::string>();
      // A job folder's name (JobName: digits), never a path that leads elsewhere.
      if (r.job.empty() || r.job.size() > 12 ||
          r.job.find_first_not_of("0123456789") != std::string::npos) {
        throw SweepError(sweep_file.string() + ": job name '" + r.job +
                         "' is not a job folder's (digits only)");
      }
      for (const AxisInfo& a : axes) {
        const Json& value = j.at("axes").at(a.name);
        const auto at = std::find(a.values.begin(), a.values.end(), value);
        if (at == a.values.end())
          throw SweepError(sweep_file.string() + ": job " + r.job + ": unknown " + a.name +
                           " value");
        r.choice.push_back(static_cast<size_t>(at - a.values.begin()));
      }
      const fs::path job_dir = dir / "jobs" / r.job;
      const fs::path result_file = job_dir / "result.json";
      if (!fs::exists(result_file)) {
        r.status = "missing";
        (fs::exists(job_dir) ? c.unfinished : c.missing).push_back(r.job);
        rows.push_back(std::move(r));
        continue;
      }
      const Json result = ReadJson(result_file);
      if (result.value("axes", Json()) != j.at("axes")) {
        throw SweepError(result_file.string() +
                         ": the result of another job (its axes differ from sweep.json's)");
      }
      r.status = result.at("status").get<std::string>();
      r.message = result.value("message", std::string());
      if (result.contains("metrics")) r.metrics = result["metrics"];
      if (result.contains("timing")) r.timing = result["timing"];
      c.ok += r.status == kJobOk;
      c.errors += r.status == kJobError;
      if (r.status == kJobError) c.failed.push_back(r.job + ": error: " + r.message);
      c.expectations_failed += r.status == kJobExpectationsFailed;
      rows.push_back(std::move(r));
    }
  } catch (const Json::exception& e) {
    throw SweepError(sweep_file.string() + " or a result.json: malformed (" + e.what() + ")");
  }
  c.jobs = rows.size();

  std::error_code ec;
  fs::create_directories(dir / "plots", ec);
  if (ec) throw OutputError((dir / "plots").string() + ": cannot create folder: " + ec.message());
  AtomicFileSet files(dir);
  files.AddText("results.csv", ResultsCsv(axes, rows));
  files.AddText("results.md", ResultsMarkdown(sweep, axes, rows, c));
  files.AddText("timing.csv", TimingCsv(rows));
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].labels.size() < 2) continue;
    for (const PlotMetric& m : kPlotMetrics) {
      files.AddText("plots/" + std::string(m.stem) + "_vs_" + axes[a].name + ".png",
                    PlotPng(axes, a, rows, m));
    }
  }
  files.Commit();
  return c;
}

}  // namespace mjr::run
