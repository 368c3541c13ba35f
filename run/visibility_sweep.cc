#include "run/visibility_sweep.h"

#include <sys/wait.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/file_io.h"
#include "common/png.h"
#include "common/shell_quote.h"
#include "run/expectations.h"
#include "run/plot_panel.h"
#include "sensor/corruption.h"
#include "training/eval/mem_plot.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A value of the tables: the number, or "" / "—" when there is none.
std::string Opt(const std::optional<double>& v, const char* none) {
  return v ? Fmt("%.3f", *v) : none;
}

std::string RunName(double v) { return "vis_" + VisibilityName(v); }

// The haze pipeline of one visibility: depth_haze at it, or no stage for clear air.
std::string PipelineYaml(double v) {
  if (std::isinf(v)) return "[]\n";
  return "- {name: depth_haze, visibility_m: " + Fmt("%.17g", v) + "}\n";
}

SensorAtVisibility ReadSensor(const nlohmann::json& totals, const std::string& sensor) {
  const nlohmann::json& v = totals.at(sensor).at("victims");
  SensorAtVisibility s;
  s.found = v.at("found").get<int>();
  s.total = v.at("total").get<int>();
  s.false_reports = v.at("false_reports").get<int>();
  if (s.found > 0) {
    s.median_range_m = v.at("median_range_m").get<double>();
    s.median_error_m = v.at("median_error_m").get<double>();
  }
  return s;
}

nlohmann::ordered_json SensorJson(const SensorAtVisibility& s) {
  nlohmann::ordered_json j = {{"found", s.found},
                              {"total", s.total},
                              {"false_reports", s.false_reports}};
  j["median_range_m"] = s.median_range_m ? nlohmann::ordered_json(*s.median_range_m) : nullptr;
  j["median_error_m"] = s.median_error_m ? nlohmann::ordered_json(*s.median_error_m) : nullptr;
  return j;
}

std::string Csv(const std::vector<VisibilityPoint>& points) {
  std::string s =
      "visibility_m,sensor,found,total,false_reports,median_range_m,median_error_m\n";
  for (const VisibilityPoint& p : points) {
    for (const auto& [name, v] : {std::pair<const char*, const SensorAtVisibility*>{
                                      "vision", &p.vision},
                                  {"victim_sensor", &p.victim_sensor}}) {
      s += VisibilityName(p.visibility_m) + ',' + name + ',' + std::to_string(v->found) + ',' +
           std::to_string(v->total) + ',' + std::to_string(v->false_reports) + ',' +
           Opt(v->median_range_m, "") + ',' + Opt(v->median_error_m, "") + '\n';
    }
  }
  return s;
}

std::string Markdown(const std::string& scenario, const std::vector<VisibilityPoint>& points) {
  std::string s = "# Victims found against dust visibility\n\nScenario: `" + scenario +
                  "`. Camera images hazed by `depth_haze` (Koschmieder, β = 3.912 / "
                  "visibility, dust airlight); the VictimSensor's rays are not.\n\n"
                  "| visibility | vision found | vision range | vision error | vision false | "
                  "VictimSensor found | VictimSensor range | VictimSensor error | "
                  "VictimSensor false | real time |\n"
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const VisibilityPoint& p : points) {
    const std::string vis = std::isinf(p.visibility_m) ? "clear" : VisibilityName(p.visibility_m) + " m";
    s += "| " + vis;
    for (const SensorAtVisibility* v : {&p.vision, &p.victim_sensor}) {
      s += " | " + std::to_string(v->found) + " of " + std::to_string(v->total) + " | " +
           Opt(v->median_range_m, "—") + " | " + Opt(v->median_error_m, "—") + " | " +
           std::to_string(v->false_reports);
    }
    s += " | " + Fmt("%.2f", p.real_time_factor) + "× |\n";
  }
  return s + "\nRanges and errors in metres: medians over the victims found, first confirmed "
             "detection.\n";
}

// The x position of a visibility on the chart: clear air sits at twice the largest finite
// visibility (at least 60 m), labelled apart.
double ChartX(double v, double clear_x) { return std::isinf(v) ? clear_x : v; }

cv::Mat Chart(const std::vector<VisibilityPoint>& points) {
  double finite_max = 0, finite_min = HUGE_VAL;
  for (const VisibilityPoint& p : points) {
    if (std::isinf(p.visibility_m)) continue;
    finite_max = std::max(finite_max, p.visibility_m);
    finite_min = std::min(finite_min, p.visibility_m);
  }
  if (finite_max <= 0) finite_max = finite_min = 30;
  const double clear_x = std::max(60.0, 2 * finite_max);
  const double x_lo = 0.7 * std::min(finite_min, clear_x), x_hi = 1.4 * clear_x;
  auto series = [&](const char* name, auto value) {
    Series s;
    s.name = name;
    for (const VisibilityPoint& p : points) {
      s.x.push_back(ChartX(p.visibility_m, clear_x));
      s.y.push_back(value(p));
    }
    return s;
  };
  double range_hi = 1, error_hi = 0.1;
  int total = 1;
  for (const VisibilityPoint& p : points) {
    for (const SensorAtVisibility* v : {&p.vision, &p.victim_sensor}) {
      range_hi = std::max(range_hi, v->median_range_m.value_or(0));
      error_hi = std::max(error_hi, v->median_error_m.value_or(0));
      total = std::max(total, v->total);
    }
  }
  training::MemPlot plot(1500, 520);
  pladv(0);
  // "clear" under the clear-air points, in the panel just drawn.
  auto mark_clear = [&](double y) {
    plcol0(training::kPlotInk);
    plptex(std::log10(clear_x), y, 1, 0, 0.5, "clear");
  };
  const char* x_label = "visibility, m (log scale)";
  const double panels[3][2] = {{0.06, 0.32}, {0.39, 0.65}, {0.72, 0.98}};
  DrawPanel({panels[0][0], panels[0][1], 0.14, 0.88, "Victims found", x_label, "victims",
             x_lo, x_hi, 0, 1.5 * total, false, PL_POSITION_LEFT | PL_POSITION_TOP, true},
            {series("vision", [](const VisibilityPoint& p) -> std::optional<double> {
               return p.vision.found;
             }),
             series("VictimSensor", [](const VisibilityPoint& p) -> std::optional<double> {
               return p.victim_sensor.found;
             })});
  mark_clear(0.2);
  DrawPanel({panels[1][0], panels[1][1], 0.14, 0.88, "First-detection range (median)", x_label,
             "m", x_lo, x_hi, 0, 1.5 * range_hi, false, PL_POSITION_LEFT | PL_POSITION_TOP,
             true},
            {series("vision", [](const VisibilityPoint& p) { return p.vision.median_range_m; }),
             series("VictimSensor",
                    [](const VisibilityPoint& p) { return p.victim_sensor.median_range_m; })});
  mark_clear(0.04 * range_hi);
  DrawPanel({panels[2][0], panels[2][1], 0.14, 0.88, "Position error (median)", x_label, "m",
             x_lo, x_hi, 0, 1.5 * error_hi, false, PL_POSITION_LEFT | PL_POSITION_TOP, true},
            {series("vision", [](const VisibilityPoint& p) { return p.vision.median_error_m; }),
             series("VictimSensor",
                    [](const VisibilityPoint& p) { return p.victim_sensor.median_error_m; })});
  mark_clear(0.04 * error_hi);
  return plot.Bgr();
}

}  // namespace

std::vector<double> ParseVisibilities(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "inf") {
      out.push_back(kClearVisibility);
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument("--visibilities '" + text + "': '" + item +
                                  "' is not inf or a visibility above 0 m");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--visibilities: no visibility given");
  for (size_t i = 0; i < out.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (out[k] == out[i]) {
        throw std::invalid_argument("--visibilities '" + text + "': " +
                                    VisibilityName(out[i]) + " given twice");
      }
    }
  }
  return out;
}

std::string VisibilityName(double v) { return std::isinf(v) ? "inf" : Fmt("%g", v); }

VisibilityPoint ReadVisibilityPoint(const fs::path& run_dir, double visibility_m) {
  auto read = [&](const char* name) {
    const fs::path f = run_dir / name;
    const std::string text = ReadFileBytes(f);
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(f.string() + ": not JSON (" + e.what() + ")");
    }
  };
  const nlohmann::json comparison = read("comparison.json");
  const nlohmann::json summary = read("summary.json");
  try {
    VisibilityPoint p;
    p.visibility_m = visibility_m;
    p.vision = ReadSensor(comparison.at("totals"), "vision");
    p.victim_sensor = ReadSensor(comparison.at("totals"), "victim_sensor");
    p.real_time_factor = summary.at("real_time_factor").get<double>();
    p.run_dir = run_dir.filename().string();
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error((run_dir / "comparison.json").string() +
                             ": no vision and victim_sensor victim totals (" + e.what() + ")");
  }
}

std::vector<VisibilityPoint> RunVisibilitySweep(
    const VisibilitySweepRequest& rq, const std::function<void(size_t, size_t)>& progress) {
  if (rq.workers < 1) throw std::invalid_argument("--workers must be at least 1");
  fs::create_directories(rq.out);
  std::vector<size_t> todo;
  for (size_t i = 0; i < rq.visibilities.size(); ++i) {
    const double v = rq.visibilities[i];
    if (!(v > 0)) throw std::invalid_argument("visibility " + Fmt("%g", v) + " m: must be > 0");
    if (!fs::exists(rq.out / RunName(v) / "comparison.json")) todo.push_back(i);
  }
  const size_t total = rq.visibilities.size();
  std::atomic<size_t> next{0}, done{total - todo.size()};
  std::mutex mutex;
  std::string failure;
  if (progress) progress(done, total);
  auto worker = [&] {
    for (size_t k = next++; k < todo.size(); k = next++) {
      const double v = rq.visibilities[todo[k]];
      const fs::path pipeline = rq.out / (RunName(v) + ".yaml");
      const fs::path log = rq.out / (RunName(v) + ".log");
      WriteFileAtomic(pipeline, PipelineYaml(v));
      std::string cmd = ShellQuote(rq.exe.string()) + " run " +
                        ShellQuote(rq.scenario.string()) + " --out " +
                        ShellQuote((rq.out / RunName(v)).string()) + " --corruptions " +
                        ShellQuote(pipeline.string()) + " --quiet";
      if (rq.duration_s) cmd += " --duration " + Fmt("%.17g", *rq.duration_s);
      cmd += " > " + ShellQuote(log.string()) + " 2>&1";
      const int status = std::system(cmd.c_str());
      std::lock_guard<std::mutex> lock(mutex);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      // A run whose expectations failed finished its outputs: it counts.
      if (code != 0 && code != kExitExpectationsFailed && failure.empty()) {
        failure = "visibility " + VisibilityName(v) + ": mjrescue run exited with " +
                  std::to_string(code) + "; see " + log.string();
      }
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::min<int>(rq.workers, static_cast<int>(todo.size())); ++w)
    threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  std::vector<VisibilityPoint> points;
  for (const double v : rq.visibilities) points.push_back(ReadVisibilityPoint(rq.out / RunName(v), v));
  return points;
}

void WriteVisibilitySweep(const fs::path& dir, const std::string& scenario,
                          const std::vector<VisibilityPoint>& points) {
  nlohmann::ordered_json j = {{"scenario", scenario}, {"corruption", "depth_haze"}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const VisibilityPoint& p : points) {
    list.push_back({{"visibility_m", std::isinf(p.visibility_m)
                                         ? nlohmann::ordered_json("inf")
                                         : nlohmann::ordered_json(p.visibility_m)},
                    {"run", p.run_dir},
                    {"vision", SensorJson(p.vision)},
                    {"victim_sensor", SensorJson(p.victim_sensor)},
                    {"real_time_factor", p.real_time_factor}});
  }
  j["points"] = list;
  const std::string csv = Csv(points), md = Markdown(scenario, points);
  const std::string png = EncodePng(Chart(points));
  AtomicFileSet files(dir);
  files.AddText("visibility.csv", csv);
  files.AddText("visibility.json", j.dump(1) + "\n");
  files.AddText("visibility.md", md);
  files.AddText("visibility.png", png);
  files.Commit();
}

}  // namespace mjr::run
