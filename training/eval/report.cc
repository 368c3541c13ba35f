#include "training/eval/report.h"

#include <plplot/plplot.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "common/file_io.h"
#include "common/png.h"
#include "training/eval/mem_plot.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;

constexpr int kPlotWidth = 800, kPlotHeight = 600;  // pixels

// A file of a report folder: its name and bytes.
using File = std::pair<std::string, std::string>;

// printf-style number formatting in the C locale's digits ("%.3f" -> "0.667").
std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A number for CSV: six significant digits, no trailing zeros.
std::string CsvNum(double v) { return Fmt("%.6g", v); }

// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A Markdown table cell: pipes escaped, line breaks as spaces.
std::string MdCell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// A relative link target for Markdown: bytes outside A-Z a-z 0-9 - . _ ~ / percent-encoded.
std::string MdLink(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned>(c));
      out += hex;
    }
  }
  return out;
}

// Text for PLplot, whose escape character '#' is doubled.
std::string PlText(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '#' ? std::string("##") : std::string(1, c);
  return out;
}

// The distinct classes of the reports in first-seen order, joined by ", ".
std::string Classes(const std::vector<CascadeReport>& reports) {
  std::vector<std::string> seen;
  for (const CascadeReport& r : reports) {
    if (std::find(seen.begin(), seen.end(), r.cls) == seen.end()) seen.push_back(r.cls);
  }
  std::string out;
  for (const std::string& c : seen) out += (out.empty() ? "" : ", ") + c;
  return out;
}

nlohmann::ordered_json BinsJson(const std::vector<Bin>& bins) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Bin& b : bins) {
    nlohmann::ordered_json j;
    j["label"] = b.label;
    j["lo"] = b.lo;
    j["hi"] = b.hi;
    j["positives"] = b.positives;
    j["found"] = b.found;
    j["recall"] = b.recall;
    a.push_back(std::move(j));
  }
  return a;
}

// ---- Text files -------------------------------------------------------------------------

const char kCsvHeader[] =
    "cascade,class,images,positives,true_positives,false_positives,ignored,painted_false,"
    "recall,false_share,fppi,precision,ap50,ms_per_image\n";

std::string CsvRow(const CascadeReport& r) {
  const Summary& s = r.summary;
  return CsvField(r.name) + "," + CsvField(r.cls) + "," + std::to_string(s.images) + "," +
         std::to_string(s.positives) + "," + std::to_string(s.true_positives) + "," +
         std::to_string(s.false_positives) + "," + std::to_string(s.ignored) + "," +
         std::to_string(s.painted_false) + "," + CsvNum(s.recall) + "," + CsvNum(s.false_share) +
         "," + CsvNum(s.fppi) + "," + CsvNum(s.precision) + "," + CsvNum(s.ap50) + "," +
         CsvNum(r.ms_per_image) + "\n";
}

std::string RocCsv(const CascadeReport& r) {
  std::string out = "stages,recall,fppi,false_share\n";
  for (const RocPoint& p : r.roc) {
    out += std::to_string(p.stages) + "," + CsvNum(p.recall) + "," + CsvNum(p.fppi) + "," +
           CsvNum(p.false_share) + "\n";
  }
  return out;
}

const char kMdSummaryHeader[] =
    "| cascade | class | images | positives | recall % | share false % | FPPI | precision | "
    "AP50 | true | false | ignored | painted false | ms/image |\n"
    "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";

// One summary row; `name` is the first cell as written (a link, say).
std::string MdSummaryRow(const std::string& name, const CascadeReport& r) {
  const Summary& s = r.summary;
  return "| " + name + " | " + MdCell(r.cls) + " | " + std::to_string(s.images) + " | " +
         std::to_string(s.positives) + " | " + Fmt("%.1f", 100 * s.recall) + " | " +
         Fmt("%.1f", 100 * s.false_share) + " | " + Fmt("%.3f", s.fppi) + " | " +
         Fmt("%.3f", s.precision) + " | " + Fmt("%.3f", s.ap50) + " | " +
         std::to_string(s.true_positives) + " | " + std::to_string(s.false_positives) + " | " +
         std::to_string(s.ignored) + " | " + std::to_string(s.painted_false) + " | " +
         Fmt("%.1f", r.ms_per_image) + " |\n";
}

std::string MdBins(const std::string& title, const std::string& column,
                   const std::vector<Bin>& bins) {
  std::string out = "\n## Recall by " + title + "\n\n";
  if (bins.empty()) return out + "(none)\n";
  out += "| " + column + " | positives | found | recall % |\n|---|---:|---:|---:|\n";
  for (const Bin& b : bins) {
    out += "| " + MdCell(b.label) + " | " + std::to_string(b.positives) + " | " +
           std::to_string(b.found) + " | " + Fmt("%.1f", 100 * b.recall) + " |\n";
  }
  return out;
}

std::string MetricsMd(const CascadeReport& r) {
  std::string out = "# " + MdCell(r.name) + ": " + MdCell(r.cls) + "\n\n";
  out += "Cascade `" + r.path + "` on " + std::to_string(r.summary.images) + " images with " +
         std::to_string(r.summary.positives) + " positives; detection: " +
         DetectOptionsText(r.detect, r.skin_gate) + ".\n\n";
  out += kMdSummaryHeader + MdSummaryRow(MdCell(r.name), r);
  out += "\n## ROC (first k stages)\n\n";
  if (r.roc.empty()) {
    out += "(none)\n";
  } else {
    out += "| stages | recall % | FPPI | share false % |\n|---:|---:|---:|---:|\n";
    for (const RocPoint& p : r.roc) {
      out += "| " + std::to_string(p.stages) + " | " + Fmt("%.1f", 100 * p.recall) + " | " +
             Fmt("%.3f", p.fppi) + " | " + Fmt("%.1f", 100 * p.false_share) + " |\n";
    }
  }
  out += MdBins("distance", "distance", r.by_distance);
  out += MdBins("size", "box height", r.by_size);
  out += MdBins("world", "world", r.by_world);
  out += MdBins("lighting", "lighting", r.by_lighting);
  return out;
}

// Recall by distance of every cascade side by side: one row per bin label (in first-seen
// order), one column per cascade, "80.0 (8/10)" or "–" where a cascade lacks the bin.
std::string MdDistanceComparison(const std::vector<CascadeReport>& reports) {
  std::vector<std::string> labels;
  for (const CascadeReport& r : reports) {
    for (const Bin& b : r.by_distance) {
      if (std::find(labels.begin(), labels.end(), b.label) == labels.end()) {
        labels.push_back(b.label);
      }
    }
  }
  std::string out = "\n## Recall by distance\n\n";
  if (labels.empty()) return out + "(none)\n";
  out += "| distance |";
  std::string rule = "|---|";
  for (const CascadeReport& r : reports) {
    out += " " + MdCell(r.name) + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const std::string& label : labels) {
    out += "| " + MdCell(label) + " |";
    for (const CascadeReport& r : reports) {
      const auto it = std::find_if(r.by_distance.begin(), r.by_distance.end(),
                                   [&](const Bin& b) { return b.label == label; });
      if (it == r.by_distance.end()) {
        out += " – |";
        continue;
      }
      out += " ";
      out += Fmt("%.1f", 100 * it->recall) + " (" + std::to_string(it->found) + "/" +
             std::to_string(it->positives) + ") |";
    }
    out += "\n";
  }
  return out;
}

std::string ComparisonMd(const std::vector<CascadeReport>& reports) {
  std::string out = "# Comparison of " + std::to_string(reports.size()) +
                    " cascades: " + MdCell(Classes(reports)) + "\n\n";
  out += "Detection: " +
         DetectOptionsText(reports.front().detect, reports.front().skin_gate) + ".\n\n";
  out += kMdSummaryHeader;
  for (const CascadeReport& r : reports) {
    std::string link = "[";
    link += MdCell(r.name) + "](" + MdLink(r.name + "/metrics.md") + ")";
    out += MdSummaryRow(link, r);
  }
  return out + MdDistanceComparison(reports);
}

// ---- Plots ------------------------------------------------------------------------------


// One curve: points (x, y), each with an optional label written beside it.
struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<std::string> labels;
};

// Axes, range and labels of a plot.
struct PlotFrame {
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  bool legend = false;
  PLINT legend_position = PL_POSITION_RIGHT | PL_POSITION_BOTTOM;
  bool log_x = false;  ///< x values and range are log10 of the data; decades on the axis
};

// Draws the curves (lines with markers, labelled points) on a grid; 800 × 600 BGR.
cv::Mat DrawPlot(const PlotFrame& f, const std::vector<Series>& series) {
  MemPlot plot(kPlotWidth, kPlotHeight);
  pladv(0);
  plvsta();
  plwind(f.x_min, f.x_max, f.y_min, f.y_max);
  plcol0(kPlotGrid);
  plbox(f.log_x ? "gl" : "g", 0, 0, "g", 0, 0);
  plcol0(kPlotInk);
  plbox(f.log_x ? "bcnstl" : "bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(PlText(f.x_label).c_str(), PlText(f.y_label).c_str(), PlText(f.title).c_str());

  // Each curve: its line, its markers, then its point labels in small type.
  const double dx = 0.01 * (f.x_max - f.x_min), dy = 0.015 * (f.y_max - f.y_min);
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const int n = static_cast<int>(s.x.size());
    plcol0(kPlotFirstSeries + static_cast<int>(i % kPlotSeriesColours));
    if (n >= 2) plline(n, s.x.data(), s.y.data());
    if (n >= 1) plstring(n, s.x.data(), s.y.data(), PlotMarker(i));
    plschr(0, 0.6);
    for (int k = 0; k < n && k < static_cast<int>(s.labels.size()); ++k) {
      if (!s.labels[k].empty()) {
        plptex(s.x[k] + dx, s.y[k] + dy, 1, 0, 0, PlText(s.labels[k]).c_str());
      }
    }
    plschr(0, 1.0);
  }

  // Legend: line and marker of each curve with its name.
  if (f.legend && !series.empty()) {
    const int n = static_cast<int>(series.size());
    std::vector<PLINT> opt(n, PL_LEGEND_LINE | PL_LEGEND_SYMBOL), text_colours(n, kPlotInk), colours(n),
        styles(n, 1), symbol_numbers(n, 3);
    std::vector<PLFLT> widths(n, 1.0), symbol_scales(n, 1.0);
    std::vector<std::string> names(n);
    std::vector<const char*> text(n), symbols(n);
    for (int i = 0; i < n; ++i) {
      colours[i] = kPlotFirstSeries + i % kPlotSeriesColours;
      names[i] = PlText(series[i].name);
      text[i] = names[i].c_str();
      symbols[i] = PlotMarker(i);
    }
    PLFLT legend_width = 0, legend_height = 0;
    plschr(0, 0.8);
    pllegend(&legend_width, &legend_height, PL_LEGEND_BOUNDING_BOX,
             f.legend_position | PL_POSITION_INSIDE, 0.02, 0.02, 0.08, kPlotBackground, kPlotInk, 1, 0, 0,
             n, opt.data(), 1.0, 1.0, 2.0, 0.0, text_colours.data(), text.data(), nullptr, nullptr,
             nullptr, nullptr, colours.data(), styles.data(), widths.data(), colours.data(),
             symbol_scales.data(), symbol_numbers.data(), symbols.data());
  }
  return plot.Bgr();
}

// Recall against false positives per image, one curve per cascade: its ROC points labelled
// by stages, or its summary point alone when it has no ROC.
cv::Mat RocPlot(const std::vector<CascadeReport>& reports) {
  // False positives per image span decades (windows of one stage against the grouped
  // detections of all): a log axis, values below 10^-3 drawn at 10^-3.
  static constexpr double kFloor = 1e-3;
  auto lx = [](double x) { return std::log10(std::max(std::isfinite(x) ? x : kFloor, kFloor)); };
  std::vector<Series> series;
  double x_lo = 1e9, x_hi = -1e9;
  for (const CascadeReport& r : reports) {
    Series s;
    s.name = r.name;
    for (const RocPoint& p : r.roc) {
      s.x.push_back(lx(p.fppi));
      s.y.push_back(p.recall);
      s.labels.push_back(std::to_string(p.stages));
    }
    // The grouped detections' operating point, labelled "det".
    s.x.push_back(lx(r.summary.fppi));
    s.y.push_back(r.summary.recall);
    s.labels.push_back("det");
    for (const double x : s.x) {
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
    }
    series.push_back(std::move(s));
  }
  PlotFrame f;
  f.title = Classes(reports) + ": recall against false positives per image";
  f.x_label = "false positives per image (k-stage windows; det = detections)";
  f.y_label = "recall";
  f.log_x = true;
  f.x_min = std::floor(x_lo);
  f.x_max = std::max(std::ceil(x_hi), f.x_min + 1);
  f.y_max = 1.05;
  f.legend = reports.size() > 1;
  return DrawPlot(f, series);
}

// Recall at each distance bin's centre, one curve per cascade (bins without positives
// are left out).
cv::Mat DistancePlot(const std::vector<CascadeReport>& reports) {
  std::vector<Series> series;
  double lo = 0, hi = 0;
  bool any = false;
  for (const CascadeReport& r : reports) {
    Series s;
    s.name = r.name;
    for (const Bin& b : r.by_distance) {
      lo = any ? std::min(lo, b.lo) : b.lo;
      hi = any ? std::max(hi, b.hi) : b.hi;
      any = true;
      if (b.positives == 0) continue;
      s.x.push_back(0.5 * (b.lo + b.hi));
      s.y.push_back(b.recall);
    }
    series.push_back(std::move(s));
  }
  PlotFrame f;
  f.title = Classes(reports) + ": recall by distance";
  f.x_label = "distance from the camera (m)";
  f.y_label = "recall";
  if (any && hi > lo) {
    f.x_min = lo;
    f.x_max = hi;
  }
  f.y_max = 1.05;
  f.legend = reports.size() > 1;
  f.legend_position = PL_POSITION_RIGHT | PL_POSITION_TOP;
  return DrawPlot(f, series);
}

// The files of one report's folder.
std::vector<File> ReportFiles(const CascadeReport& r, const cv::Mat& sheet) {
  std::vector<File> files = {
      {"metrics.json", MetricsJson(r).dump(1) + "\n"},
      {"metrics.md", MetricsMd(r)},
      {"metrics.csv", kCsvHeader + CsvRow(r)},
      {"roc.csv", RocCsv(r)},
      {"roc.png", EncodePng(RocPlot({r}))},
      {"recall_by_distance.png", EncodePng(DistancePlot({r}))},
  };
  if (!sheet.empty()) files.emplace_back("contact_sheet.png", EncodePng(sheet));
  return files;
}

// Throws unless every report has a distinct name usable as one folder name.
void CheckFolderNames(const std::vector<CascadeReport>& reports) {
  std::set<std::string> seen;
  for (const CascadeReport& r : reports) {
    if (r.name.empty() || r.name == "." || r.name == ".." ||
        r.name.find_first_of("/\\") != std::string::npos) {
      throw std::invalid_argument("WriteReport: cascade name \"" + r.name +
                                  "\" is not a folder name");
    }
    if (!seen.insert(r.name).second) {
      throw std::invalid_argument("WriteReport: two cascades are named \"" + r.name +
                                  "\"; names must differ to get folders of their own");
    }
  }
}

}  // namespace

cv::Mat ContactSheet(const std::vector<Tile>& tiles, int columns, int tile_px) {
  if (columns < 1 || tile_px < 1) {
    throw std::invalid_argument("ContactSheet: columns (" + std::to_string(columns) +
                                ") and tile_px (" + std::to_string(tile_px) +
                                ") must be at least 1");
  }
  if (tiles.empty()) return cv::Mat();
  constexpr int kGap = 4, kCaption = 18;  // pixels
  constexpr double kFontScale = 0.4;
  const int cols = std::min<int>(columns, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
  cv::Mat sheet(kGap + rows * (tile_px + kCaption + kGap), kGap + cols * (tile_px + kGap), CV_8UC3,
                cv::Scalar(255, 255, 255));

  for (size_t i = 0; i < tiles.size(); ++i) {
    const cv::Mat& in = tiles[i].bgr;
    if (in.empty() || in.depth() != CV_8U ||
        (in.channels() != 1 && in.channels() != 3 && in.channels() != 4)) {
      throw std::invalid_argument("ContactSheet: tile " + std::to_string(i) +
                                  " is empty or not 8-bit with 1, 3 or 4 channels");
    }
    // To BGR, resized to fit the square with its aspect kept, centred in it.
    cv::Mat bgr;
    if (in.channels() == 1)
      cv::cvtColor(in, bgr, cv::COLOR_GRAY2BGR);
    else if (in.channels() == 4)
      cv::cvtColor(in, bgr, cv::COLOR_BGRA2BGR);
    else
      bgr = in;
    const double scale =
        std::min(static_cast<double>(tile_px) / bgr.cols, static_cast<double>(tile_px) / bgr.rows);
    const cv::Size size(std::clamp(static_cast<int>(std::lround(bgr.cols * scale)), 1, tile_px),
                        std::clamp(static_cast<int>(std::lround(bgr.rows * scale)), 1, tile_px));
    cv::Mat fitted;
    cv::resize(bgr, fitted, size, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    const int x0 = kGap + static_cast<int>(i % cols) * (tile_px + kGap);
    const int y0 = kGap + static_cast<int>(i / cols) * (tile_px + kCaption + kGap);
    fitted.copyTo(sheet(cv::Rect(x0 + (tile_px - size.width) / 2, y0 + (tile_px - size.height) / 2,
                                 size.width, size.height)));

    // The caption under it, in ASCII, cut to the tile's width.
    std::string caption;
    for (const char c : tiles[i].caption) {
      caption += (c >= 32 && c < 127) ? c : '?';
    }
    int baseline = 0;
    while (!caption.empty() &&
           cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline).width >
               tile_px) {
      caption.pop_back();
    }
    cv::putText(sheet, caption, cv::Point(x0, y0 + tile_px + kCaption - 5),
                cv::FONT_HERSHEY_SIMPLEX, kFontScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return sheet;
}

std::string DetectOptionsText(const sensor::DetectOptions& o) {
  const auto size = [](cv::Size z) {
    return std::to_string(z.width) + " × " + std::to_string(z.height) + " pixels";
  };
  std::string out = "scale factor " + Fmt("%g", o.scale_factor) + ", " +
                    std::to_string(o.min_neighbors) + " neighbours, windows from " +
                    (o.min_size.area() > 0 ? size(o.min_size) : std::string("any size")) +
                    " to " + (o.max_size.area() > 0 ? size(o.max_size) : std::string("the image"));
  if (!o.edges.enabled) return out + ", no edge pruning";
  return out + ", edge pruning (Canny " + Fmt("%g", o.edges.canny_low) + "," +
         Fmt("%g", o.edges.canny_high) + ", edge density at least " +
         Fmt("%g", o.edges.min_density) + ")";
}

std::string DetectOptionsText(const sensor::DetectOptions& o, double skin_gate) {
  std::string out = DetectOptionsText(o);
  if (skin_gate > 0) {
    out += ", then a skin check (at least " + Fmt("%g", skin_gate) +
           " of the box centre skin-coloured)";
  }
  return out;
}

nlohmann::ordered_json MetricsJson(const CascadeReport& r) {
  const Summary& s = r.summary;
  nlohmann::ordered_json j;
  j["class"] = r.cls;
  j["cascade"] = r.path;
  j["detect"] = r.detect.ToJson();
  if (r.skin_gate > 0) j["skin_gate"] = r.skin_gate;
  j["images"] = s.images;
  j["positives"] = s.positives;
  j["true_positives"] = s.true_positives;
  j["false_positives"] = s.false_positives;
  j["ignored"] = s.ignored;
  j["painted_false"] = s.painted_false;
  j["recall"] = s.recall;
  j["false_share"] = s.false_share;
  j["fppi"] = s.fppi;
  j["precision"] = s.precision;
  j["ap50"] = s.ap50;
  j["ms_per_image"] = r.ms_per_image;
  j["roc"] = nlohmann::ordered_json::array();
  for (const RocPoint& p : r.roc) {
    nlohmann::ordered_json q;
    q["stages"] = p.stages;
    q["recall"] = p.recall;
    q["fppi"] = p.fppi;
    q["false_share"] = p.false_share;
    j["roc"].push_back(std::move(q));
  }
  j["by_distance"] = BinsJson(r.by_distance);
  j["by_size"] = BinsJson(r.by_size);
  j["by_world"] = BinsJson(r.by_world);
  j["by_lighting"] = BinsJson(r.by_lighting);
  return j;
}

std::vector<std::pair<std::string, std::string>> RobustnessFiles(
    const std::vector<RobustnessReport>& robustness) {
  std::vector<std::pair<std::string, std::string>> files;
  if (robustness.empty()) return files;
  std::string md = "# Robustness to image corruptions: " + MdCell(robustness.front().cls) + "\n\n";
  md += "AP50 on the dataset's images corrupted by each corruption at each severity "
        "(docs/corruptions.md); mPC is their mean, rPC = mPC / clean AP50 (Michaelis et al., "
        "2019).\n\n";
  md += "| cascade | clean AP50 | mPC | rPC % |\n|---|---:|---:|---:|\n";
  for (const RobustnessReport& r : robustness) {
    md += "| " + MdCell(r.cascade) + " | " + Fmt("%.3f", r.clean.ap50) + " | " + Fmt("%.3f", r.mpc) +
          " | " + Fmt("%.1f", 100 * r.rpc) + " |\n";
  }
  std::string csv = "cascade,class,corruption,severity,images,positives,true_positives,"
                    "false_positives,recall,false_share,fppi,ap50\n";
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  for (const RobustnessReport& r : robustness) {
    // Severities as columns, corruptions as rows (AP50; recall and share false below).
    std::vector<int> severities;
    for (const RobustnessCell& c : r.cells) {
      if (std::find(severities.begin(), severities.end(), c.severity) == severities.end())
        severities.push_back(c.severity);
    }
    md += "\n## " + MdCell(r.cascade) + "\n\nAP50 / recall % / share false % (clean: " +
          Fmt("%.3f", r.clean.ap50) + " / " + Fmt("%.1f", 100 * r.clean.recall) + " / " +
          Fmt("%.1f", 100 * r.clean.false_share) + ").\n\n| corruption |";
    for (int s : severities) md += Fmt(" %.0f |", s);
    md += "\n|---|";
    for (size_t k = 0; k < severities.size(); ++k) md += "---:|";
    md += "\n";
    std::string current;
    auto row = [&](const Summary& s, const std::string& name, int severity) {
      csv += CsvField(r.cascade) + "," + CsvField(r.cls) + "," + name + "," + std::to_string(severity) + "," +
             std::to_string(s.images) + "," + std::to_string(s.positives) + "," +
             std::to_string(s.true_positives) + "," + std::to_string(s.false_positives) + "," +
             CsvNum(s.recall) + "," + CsvNum(s.false_share) + "," + CsvNum(s.fppi) + "," +
             CsvNum(s.ap50) + "\n";
    };
    row(r.clean, "clean", 0);
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (const RobustnessCell& c : r.cells) {
      if (c.corruption != current) {
        if (!current.empty()) md += "\n";
        current = c.corruption;
        md += "| " + MdCell(c.corruption) + " |";
      }
      md += ' ';
      md += Fmt("%.3f", c.summary.ap50) + " / " + Fmt("%.1f", 100 * c.summary.recall) + " / " +
            Fmt("%.1f", 100 * c.summary.false_share) + " |";
      row(c.summary, c.corruption, c.severity);
      cells.push_back({{"corruption", c.corruption},
                       {"severity", c.severity},
                       {"recall", c.summary.recall},
                       {"false_share", c.summary.false_share},
                       {"fppi", c.summary.fppi},
                       {"ap50", c.summary.ap50}});
    }
    if (!current.empty()) md += "\n";
    json.push_back({{"cascade", r.cascade},
                    {"class", r.cls},
                    {"clean", {{"recall", r.clean.recall},
                               {"false_share", r.clean.false_share},
                               {"fppi", r.clean.fppi},
                               {"ap50", r.clean.ap50}}},
                    {"mpc", r.mpc},
                    {"rpc", r.rpc},
                    {"cells", cells}});
  }
  // AP50 against severity, one curve per corruption, from the clean AP50 at severity 0.
  const RobustnessReport& first = robustness.front();
  std::vector<Series> series;
  for (const RobustnessCell& c : first.cells) {
    if (series.empty() || series.back().name != c.corruption) {
      series.push_back({c.corruption, {0.0}, {first.clean.ap50}, {}});
    }
    series.back().x.push_back(c.severity);
    series.back().y.push_back(c.summary.ap50);
  }
  PlotFrame f;
  f.title = first.cls + ": " + first.cascade + " under corruptions";
  f.x_label = "severity";
  f.y_label = "AP50";
  f.x_min = -0.2;
  f.x_max = 5.2;
  f.legend = true;
  f.legend_position = PL_POSITION_LEFT | PL_POSITION_BOTTOM;
  files.emplace_back("robustness.md", md);
  files.emplace_back("robustness.csv", csv);
  files.emplace_back("robustness.json", json.dump(1) + "\n");
  files.emplace_back("robustness.png", EncodePng(DrawPlot(f, series)));
  return files;
}

void WriteReport(const fs::path& dir, const std::vector<CascadeReport>& reports,
                 const std::vector<cv::Mat>& contact_sheets,
                 const std::vector<RobustnessReport>& robustness) {
  if (reports.empty()) throw std::invalid_argument("WriteReport: no report to write");
  if (!contact_sheets.empty() && contact_sheets.size() != reports.size()) {
    throw std::invalid_argument("WriteReport: " + std::to_string(contact_sheets.size()) +
                                " contact sheets for " + std::to_string(reports.size()) +
                                " reports");
  }
  const auto sheet = [&](size_t i) {
    return contact_sheets.empty() ? cv::Mat() : contact_sheets[i];
  };

  // Every file's bytes first, so nothing is staged when one cannot be made.
  std::vector<std::pair<fs::path, std::vector<File>>> folders;
  if (reports.size() == 1) {
    folders.emplace_back(dir, ReportFiles(reports[0], sheet(0)));
  } else {
    CheckFolderNames(reports);
    std::string csv = kCsvHeader;
    for (const CascadeReport& r : reports) csv += CsvRow(r);
    folders.emplace_back(dir, std::vector<File>{
                                  {"comparison.md", ComparisonMd(reports)},
                                  {"comparison.csv", csv},
                                  {"roc.png", EncodePng(RocPlot(reports))},
                                  {"recall_by_distance.png", EncodePng(DistancePlot(reports))},
                              });
    for (size_t i = 0; i < reports.size(); ++i) {
      folders.emplace_back(dir / reports[i].name, ReportFiles(reports[i], sheet(i)));
    }
  }
  for (auto& [name, bytes] : RobustnessFiles(robustness)) {
    folders.front().second.push_back({name, std::move(bytes)});
  }

  // Stage them under temporary names (folders made as needed), then rename them all. On
  // failure the sets are dropped last-made first, so an abandoned sub-folder goes before
  // its parent.
  std::vector<std::unique_ptr<AtomicFileSet>> sets;
  try {
    for (const auto& [folder, files] : folders) {
      sets.push_back(std::make_unique<AtomicFileSet>(folder));
      for (const auto& [name, bytes] : files) sets.back()->AddText(name, bytes);
    }
    for (auto it = sets.rbegin(); it != sets.rend(); ++it) (*it)->Commit();
  } catch (...) {
    while (!sets.empty()) sets.pop_back();
    throw;
  }
}

}  // namespace mjr::training
