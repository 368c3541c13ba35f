#include "run/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "common/png.h"
#include "run/expectations.h"
#include "run/plot_panel.h"
#include "training/eval/mem_plot.h"

namespace mjr::run {
namespace {

using Json = nlohmann::ordered_json;

const char* const kSensors[] = {"vision", "victim_sensor"};
const char* const kFamilies[] = {"victims", "hands", "chairs", "plants"};

std::string SensorName(const std::string& s) { return s == "vision" ? "vision" : "VictimSensor"; }

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string Html(const std::string& s) { return XmlEscape(s); }

std::string DataUri(const std::string& png) { return "data:image/png;base64," + Base64(png); }

/// A table in both forms: rows of cells, the first row the header; `right` the columns
/// aligned right.
struct Table {
  std::vector<std::vector<std::string>> rows;
  std::set<size_t> right;

  std::string Markdown() const {
    std::string md;
    for (size_t r = 0; r < rows.size(); ++r) {
      md += "|";
      for (const std::string& c : rows[r]) md += " " + c + " |";
      md += "\n";
      if (r == 0) {
        md += "|";
        for (size_t c = 0; c < rows[0].size(); ++c) md += right.count(c) ? "---:|" : "---|";
        md += "\n";
      }
    }
    return md + "\n";
  }
  std::string ToHtml() const {
    std::string h = "<table>\n";
    for (size_t r = 0; r < rows.size(); ++r) {
      h += "<tr>";
      for (size_t c = 0; c < rows[r].size(); ++c) {
        const char* tag = r == 0 ? "th" : "td";
        h += std::string("<") + tag + (right.count(c) ? " class=\"n\"" : "") + ">" +
             Html(rows[r][c]) + "</" + tag + ">";
      }
      h += "</tr>\n";
    }
    return h + "</table>\n";
  }
};

/// The two forms of the report, written side by side.
struct Doc {
  std::string html, md;
  void Heading(const std::string& text) {
    html += "<h2>" + Html(text) + "</h2>\n";
    md += "## " + text + "\n\n";
  }
  void Para(const std::string& text) {
    html += "<p>" + Html(text) + "</p>\n";
    md += text + "\n\n";
  }
  void Add(const Table& t) {
    html += t.ToHtml();
    md += t.Markdown();
  }
  void Image(const std::string& png, const std::string& file, const std::string& alt) {
    html += "<p><img class=\"plot\" alt=\"" + Html(alt) + "\" src=\"" + DataUri(png) + "\"></p>\n";
    md += "![" + alt + "](" + file + ")\n\n";
  }
};

std::string Num(const Json& j, const char* format) {
  return j.is_number() ? Fmt(format, j.get<double>()) : "—";
}

Table SummaryTable(const ReportInputs& in) {
  const Json& s = in.summary;
  Table t;
  t.rows.push_back({"run", ""});
  t.rows.push_back({"scenario", s.value("scenario", "")});
  t.rows.push_back({"world, seed", s.value("world", "") + ", " + std::to_string(s.value("seed", 0ull))});
  t.rows.push_back({"simulated", Num(s["simulated_s"], "%.1f s") + " of " +
                                     Num(s["duration_s"], "%.1f s") +
                                     (s.value("interrupted", false) ? " (interrupted)" : "")});
  t.rows.push_back({"wall clock", Num(s["wall_s"], "%.1f s") + " (" +
                                      Num(s["real_time_factor"], "%.2f") + "× real time)"});
  t.rows.push_back({"rendering", s.value("render", true) ? "cameras rendered" : "no cameras"});
  std::string robots;
  for (const Json& r : s["robots"]) {
    if (!robots.empty()) robots += "; ";
    robots += r.value("name", "") + ": " + Num(r["distance_m"], "%.1f m") + ", " +
              "waypoints reached " + std::to_string(r.value("waypoints_reached", 0));
  }
  t.rows.push_back({"robots", robots.empty() ? "none" : robots});
  t.rows.push_back({"collisions", std::to_string(s.contains("collisions") ? s["collisions"].size() : 0)});
  return t;
}

Table ExpectationTable(const Json& expectations) {
  Table t;
  t.rows.push_back({"expectation", "sensor", "bound", "measured", "result"});
  t.right = {2, 3};
  for (const Json& e : expectations) {
    const bool at_least = e.value("bound", "") == "at_least";
    t.rows.push_back({e.value("name", ""), e.contains("sensor") ? SensorName(e["sensor"]) : "",
                      (at_least ? "≥ " : "≤ ") + Fmt("%g", e.value("value", 0.0)),
                      e["measured"].is_number() ? Fmt("%.3g", e["measured"].get<double>())
                                                : "not measured",
                      e.value("passed", false) ? "pass" : "FAIL"});
  }
  return t;
}

Table ComparisonTable(const Json& objects) {
  Table t;
  std::vector<std::string> head = {"victim", "in view"};
  std::vector<std::string> sensors;
  for (const char* s : kSensors) {
    if (!objects.contains(s)) continue;
    sensors.push_back(s);
    head.push_back(SensorName(s) + " range");
    head.push_back(SensorName(s) + " error");
  }
  t.rows.push_back(head);
  for (size_t c = 1; c < head.size(); ++c) t.right.insert(c);
  for (const Json& v : objects["comparison"]) {
    std::vector<std::string> row = {v.value("victim", ""), std::to_string(v.value("in_view_frames", 0))};
    for (const std::string& s : sensors) {
      const Json& e = v.contains(s) ? v[s] : Json::object();
      const bool found = e.value("found", false);
      row.push_back(found ? Num(e["range_m"], "%.1f m") : "—");
      row.push_back(found ? Num(e["error_m"], "%.2f m") : "—");
    }
    t.rows.push_back(row);
  }
  return t;
}

Table TotalsTable(const Json& totals) {
  Table t;
  t.rows.push_back({"sensor", "family", "found", "of them in view", "false reports", "median range",
                    "median error"});
  t.right = {2, 3, 4, 5, 6};
  for (const char* s : kSensors) {
    if (!totals.contains(s)) continue;
    for (const char* f : kFamilies) {
      if (!totals[s].contains(f)) continue;
      const Json& x = totals[s][f];
      const bool any = x.value("found", 0) > 0;
      t.rows.push_back({SensorName(s), f,
                        std::to_string(x.value("found", 0)) + " of " + std::to_string(x.value("total", 0)),
                        std::to_string(x.value("found_in_view", 0)) + " of " +
                            std::to_string(x.value("in_view", 0)),
                        std::to_string(x.value("false_reports", 0)),
                        any ? Num(x["median_range_m"], "%.1f m") : "—",
                        any ? Num(x["median_error_m"], "%.2f m") : "—"});
    }
  }
  return t;
}

Table SensorTimingTable(const Json& summary) {
  Table t;
  t.rows.push_back({"sensor", "updates", "outputs", "wall", "share of wall"});
  t.right = {1, 2, 3, 4};
  for (const auto& [name, s] : summary["sensors"].items()) {
    t.rows.push_back({name, std::to_string(s.value("updates", 0)), std::to_string(s.value("outputs", 0)),
                      Num(s["wall_s"], "%.2f s"), Fmt("%.1f %%", 100 * s.value("share_of_wall", 0.0))});
  }
  return t;
}

/// What a confirmed track is: the object it found, a duplicate, or a false report.
std::map<int, std::string> TrackMeaning(const Json& section) {
  std::map<int, std::string> m;
  for (const Json& o : section["objects"]) {
    if (o.value("found", false) && o.contains("track")) m[o["track"].get<int>()] = o.value("name", "");
  }
  for (const Json& id : section["duplicate_tracks"]) m.emplace(id.get<int>(), "duplicate");
  for (const Json& id : section["false_tracks"]) m[id.get<int>()] = "false report";
  return m;
}

void Thumbnails(Doc& doc, const ReportInputs& in) {
  for (const char* s : kSensors) {
    if (!in.objects.contains(s)) continue;
    const Json& section = in.objects[s];
    const std::map<int, std::string> meaning = TrackMeaning(section);
    std::string html = "<div class=\"thumbs\">\n";
    Table md;
    md.rows.push_back({"crop", "track", "class", "confirmed", "is"});
    size_t n = 0;
    for (const Json& t : section["tracks"]) {
      if (!t.value("confirmed", false) || !t.contains("crop")) continue;
      const std::string file = t["crop"].get<std::string>();  // "crops/<name>"
      const auto crop = in.crops.find(file.substr(file.find('/') + 1));
      if (crop == in.crops.end()) continue;
      const int id = t.value("id", 0);
      const auto it = meaning.find(id);
      const std::string is = it == meaning.end() ? "unmatched" : it->second;
      const std::string cls = t.contains("best") ? t["best"].value("class", "") : "";
      const std::string when = Num(t["confirmed_t"], "%.1f s");
      html += "<figure" + std::string(is == "false report" ? " class=\"false\"" : "") + "><img alt=\"track " +
              std::to_string(id) + "\" src=\"" + DataUri(crop->second) + "\"><figcaption>#" +
              std::to_string(id) + " " + Html(cls) + "<br>" + Html(is) + "<br>" + when +
              "</figcaption></figure>\n";
      md.rows.push_back({"![track " + std::to_string(id) + "](" + file + ")", std::to_string(id), cls, when, is});
      ++n;
    }
    html += "</div>\n";
    doc.html += "<h3>" + Html(SensorName(s)) + ": " + std::to_string(n) + " confirmed</h3>\n";
    doc.md += "### " + SensorName(s) + ": " + std::to_string(n) + " confirmed\n\n";
    if (n == 0) {
      doc.Para("No confirmed track.");
      continue;
    }
    doc.html += html;
    doc.md += md.Markdown();
  }
}

constexpr const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:24px auto;max-width:1100px;color:#222}
h1{font-size:1.5em;margin-bottom:4px}h2{border-bottom:1px solid #ccc;padding-bottom:2px}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:3px 8px}
th{background:#f0f0f0}td.n,th.n{text-align:right}
.pass{background:#d8f0d8;border:1px solid #7b7;padding:8px 12px;font-weight:bold}
.fail{background:#f6d6d6;border:1px solid #c77;padding:8px 12px;font-weight:bold}
img.map,img.plot{max-width:100%;border:1px solid #ccc}
.thumbs{display:flex;flex-wrap:wrap;gap:8px}
figure{margin:0;border:1px solid #ccc;padding:4px;text-align:center;font-size:0.8em;width:120px}
figure img{max-width:112px;max-height:112px}figure.false{background:#fbe3e3}
</style>
)";

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = static_cast<uint8_t>(bytes[i]) << 16 | static_cast<uint8_t>(bytes[i + 1]) << 8 |
                       static_cast<uint8_t>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += kAlphabet[(v >> k) & 63];
  }
  const size_t rest = bytes.size() - i;
  if (rest > 0) {
    uint32_t v = static_cast<uint8_t>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<uint8_t>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

cv::Mat RangePlot(const Json& objects) {
  std::vector<Series> series;
  double y_max = 1;
  const Json& rows = objects["comparison"];
  for (const char* s : kSensors) {
    if (!objects.contains(s)) continue;
    Series one{SensorName(s), {}, {}, false};
    for (size_t i = 0; i < rows.size(); ++i) {
      one.x.push_back(static_cast<double>(i + 1));
      const Json& e = rows[i].contains(s) ? rows[i][s] : Json::object();
      if (e.value("found", false) && e["range_m"].is_number()) {
        one.y.push_back(e["range_m"].get<double>());
        y_max = std::max(y_max, e["range_m"].get<double>());
      } else {
        one.y.push_back(std::nullopt);
      }
    }
    series.push_back(std::move(one));
  }
  training::MemPlot plot(900, 420);
  pladv(0);
  DrawPanel({0.09, 0.97, 0.14, 0.9, "Range of the first confirmed detection, per victim",
             "victim (the rows of the comparison table, in order)", "range, m", 0.5,
             std::max<double>(1.5, rows.size() + 0.5), 0, std::ceil(y_max * 1.15)},
            series);
  return plot.Bgr();
}

cv::Mat TimingPlot(const std::vector<std::pair<double, double>>& wall_by_sim) {
  Series wall{"run", {}, {}}, real{"real time", {}, {}}, factor{"real-time factor", {}, {}};
  double t_max = 1, w_max = 1, f_max = 1;
  for (const auto& [t, w] : wall_by_sim) {
    wall.x.push_back(t);
    wall.y.push_back(w);
    t_max = std::max(t_max, t);
    w_max = std::max(w_max, w);
  }
  real.x = {0, t_max};
  real.y = {0.0, t_max};
  // The factor over windows of about a twentieth of the run.
  const size_t step = std::max<size_t>(1, wall_by_sim.size() / 20);
  for (size_t i = step; i < wall_by_sim.size(); i += step) {
    const double dt = wall_by_sim[i].first - wall_by_sim[i - step].first;
    const double dw = wall_by_sim[i].second - wall_by_sim[i - step].second;
    if (dw <= 0) continue;
    factor.x.push_back(0.5 * (wall_by_sim[i].first + wall_by_sim[i - step].first));
    factor.y.push_back(dt / dw);
    f_max = std::max(f_max, dt / dw);
  }
  training::MemPlot plot(1100, 420);
  pladv(0);
  DrawPanel({0.07, 0.47, 0.14, 0.9, "Wall clock against simulated time", "simulated time, s",
             "wall clock, s", 0, t_max, 0, std::max(w_max, t_max) * 1.08, false,
             PL_POSITION_LEFT | PL_POSITION_TOP},
            {wall, real});
  DrawPanel({0.57, 0.97, 0.14, 0.9, "Real-time factor over the run", "simulated time, s",
             "simulated s per wall s", 0, t_max, 0, f_max * 1.2, false, PL_POSITION_RIGHT | PL_POSITION_TOP},
            {factor});
  return plot.Bgr();
}

ReportFiles MakeReport(const ReportInputs& in) {
  ReportFiles files;
  const Json& s = in.summary;
  const std::string title = in.description.empty() ? s.value("scenario", "run") : in.description;
  Doc doc;
  doc.html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
             "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
             "img-src data:; style-src 'unsafe-inline'\">\n<title>mjrescue: " +
             Html(title) + "</title>\n" + kStyle + "</head>\n<body>\n<h1>" + Html(title) + "</h1>\n";
  doc.md = "# " + title + "\n\n";

  // Verdict first: what CI decided.
  const Json expectations = s.contains("expectations") ? s["expectations"] : Json::array();
  size_t failed = 0;
  for (const Json& e : expectations) failed += !e.value("passed", false);
  std::string verdict;
  if (s.value("interrupted", false)) {
    verdict = "INTERRUPTED: expectations not checked";
  } else if (expectations.empty()) {
    verdict = "No expectations: the scenario sets none";
  } else if (failed == 0) {
    verdict = "PASS: all " + std::to_string(expectations.size()) + " expectations hold";
  } else {
    verdict = "FAIL: " + std::to_string(failed) + " of " + std::to_string(expectations.size()) +
              " expectations fail";
  }
  const bool pass = !s.value("interrupted", false) && failed == 0;
  doc.html += std::string("<p class=\"") + (pass ? "pass" : "fail") + "\">" + Html(verdict) + "</p>\n";
  doc.md += "**" + verdict + "**\n\n";

  doc.Heading("Run");
  doc.Add(SummaryTable(in));
  if (!expectations.empty()) {
    doc.Heading("Expectations");
    doc.Add(ExpectationTable(expectations));
  }
  if (!in.map_png.empty()) {
    doc.Heading("Map");
    doc.Para("Occupancy grid from the lasers, the robots' paths, true objects and the sensors' "
             "estimates.");
    doc.html += "<p><img class=\"map\" alt=\"map\" src=\"" + DataUri(in.map_png) + "\"></p>\n";
    doc.md += "![map](map.png)\n\n";
  }
  if (!in.objects.is_null()) {
    doc.Heading("Vision against the VictimSensor");
    doc.Para("Per victim: the range of the first confirmed detection and the final position "
             "error (comparison.md has the full table).");
    doc.Add(ComparisonTable(in.objects));
    if (s.contains("objects")) doc.Add(TotalsTable(s["objects"]));
    files.range_png = EncodePng(RangePlot(in.objects));
    doc.Image(files.range_png, "report_range.png", "range plot");
    doc.Heading("Confirmed detections");
    Thumbnails(doc, in);
  }
  doc.Heading("Timing");
  files.timing_png = EncodePng(TimingPlot(in.wall_by_sim));
  doc.Image(files.timing_png, "report_timing.png", "timing plot");
  doc.Add(SensorTimingTable(s));
  doc.html += "</body>\n</html>\n";
  files.html = std::move(doc.html);
  files.markdown = std::move(doc.md);
  return files;
}

}  // namespace mjr::run
