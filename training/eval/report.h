#pragma once
// The report of `mjrescue eval`: one cascade's (or several cascades') scores written as
// JSON, Markdown and CSV, with plots drawn by PLplot into memory and a contact sheet of
// examples. Same numbers, same bytes: plots are rasterised in memory and PNG-encoded
// deterministically, and every file is written atomically.
//
// One report, into DIR:
//   metrics.json  MetricsJson
//   metrics.md    summary table, ROC table and the recall-by tables
//   metrics.csv   a header and one row of summary numbers
//   roc.csv       stages,recall,fppi,false_share per point of the ROC
//   roc.png       recall against false positives per image, points labelled by stages
//   recall_by_distance.png
//   contact_sheet.png   when the report's sheet is not empty
// Several reports: DIR/<name>/ holds each report's files as above, and DIR gets
// comparison.md (with the first report's detect options: one eval run shares them),
// comparison.csv (one row per cascade), and roc.png and
// recall_by_distance.png overlaying every cascade with a legend.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sensor/cascade_detector.h"
#include "training/eval/metrics.h"

namespace mjr::training {

/// Everything known about one cascade's evaluation on a test set.
struct CascadeReport {
  std::string name;  ///< cascade file stem; the sub-folder name when several are compared
  std::string path;  ///< the cascade file as given
  std::string cls;   ///< the class it detects ("face_frontal", ...)
  sensor::DetectOptions detect;  ///< the detector's parameters the scores were made with
  /// The skin check's share after the cascade (sensor/skin.h), 0 when none ran; the JSON has
  /// "skin_gate" after "detect" only when one ran.
  double skin_gate = 0;
  Summary summary;
  std::vector<RocPoint> roc;     ///< the first k stages, k = 1 … stages (may be empty)
  std::vector<Bin> by_distance;  ///< recall by distance from the camera, metres
  std::vector<Bin> by_size;      ///< recall by box height, pixels
  std::vector<Bin> by_world, by_lighting;
  double ms_per_image = 0;  ///< mean detection time per image, milliseconds
};

/// One image of a contact sheet with its caption.
struct Tile {
  cv::Mat bgr;          ///< 8-bit, 1, 3 (BGR) or 4 (BGRA) channels
  std::string caption;  ///< one line, cut to the tile's width
};

/// A grid of `tiles`, left to right then top to bottom in min(columns, tiles) columns, each
/// resized to fit tile_px × tile_px with its aspect kept (letterboxed) and its caption
/// written below, on a white background: 8-bit BGR, deterministic. Empty for no tile.
/// Throws std::invalid_argument for columns or tile_px below 1, or a tile that is empty or
/// not 8-bit with 1, 3 or 4 channels.
cv::Mat ContactSheet(const std::vector<Tile>& tiles, int columns, int tile_px);

/// The detector's parameters in one line of Markdown prose, e.g. "scale factor 1.2, 3
/// neighbours, windows from 20 × 20 pixels to the image, no edge pruning".
std::string DetectOptionsText(const sensor::DetectOptions& options);
/// The same, with ", then a skin check (at least S of the box centre skin-coloured)" when
/// `skin_gate` > 0.
std::string DetectOptionsText(const sensor::DetectOptions& options, double skin_gate);

/// The report as JSON, keys in this order: class, cascade (the path), detect
/// (DetectOptions::ToJson; a max_size of 0 × 0 is the image), images, positives,
/// true_positives, false_positives, ignored, painted_false, recall, false_share, fppi,
/// precision, ap50, ms_per_image, roc ([{stages, recall, fppi, false_share}]), by_distance,
/// by_size, by_world, by_lighting ([{label, lo, hi, positives, found, recall}]).
nlohmann::ordered_json MetricsJson(const CascadeReport& report);

/// One cascade under one corruption at one severity (severity 0: the clean images).
struct RobustnessCell {
  std::string corruption;  ///< "clean" for severity 0
  int severity = 0;
  Summary summary;
};

/// One cascade's robustness.
struct RobustnessReport {
  std::string cascade;               ///< report name of the cascade
  std::string cls;
  Summary clean;
  std::vector<RobustnessCell> cells;  ///< corruption-major, severities in request order
  double mpc = 0;                     ///< mean AP50 over the cells
  double rpc = 0;                     ///< mpc / clean AP50 (0 when the clean AP50 is 0)
};

/// Writes the files listed at the top of this header into `dir` (created when missing);
/// `contact_sheets` is empty or holds one image per report (an empty Mat for none). Plots are
/// 800 × 600 PNGs titled with the class. Each file is written to a temporary name and
/// renamed, so a failure leaves no partial file. Uses a PLplot stream of its own per plot
/// and serialises plotting, so it may be called repeatedly and from several threads.
/// Throws std::invalid_argument (no report, a sheet count that does not match, several
/// reports whose names are empty, repeated or not a plain folder name) and
/// std::runtime_error (OutputError) naming the path that could not be written.
void WriteReport(const std::filesystem::path& dir, const std::vector<CascadeReport>& reports,
                 const std::vector<cv::Mat>& contact_sheets,
                 const std::vector<RobustnessReport>& robustness = {});

/// The robustness files `WriteReport` adds to `dir` when given robustness reports:
/// robustness.md (per cascade: clean AP50, mPC, rPC, and AP50 by corruption and
/// severity), robustness.csv (one row per cascade, corruption and severity: recall,
/// false share, FPPI, AP50), robustness.json and robustness.png (AP50 against severity,
/// one curve per corruption, of the first cascade), as (name, bytes).
std::vector<std::pair<std::string, std::string>> RobustnessFiles(
    const std::vector<RobustnessReport>& robustness);

}  // namespace mjr::training
