#pragma once
// A run's report for people: DIR/report.html, self-contained (styles inline, every image a
// data: URI, no script, no link out), and DIR/report.md with the same content for terminals
// and pull-request comments (images as files beside it). Both show the scenario summary,
// the expectations with pass or fail, the map, vision against the VictimSensor per victim
// with the totals, a thumbnail of every confirmed detection per sensor, and the range and
// timing plots (PLplot), which are also written as DIR/report_range.png and
// DIR/report_timing.png.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mjr::run {

/// What a report shows, all of it from the run's outputs.
struct ReportInputs {
  std::string description;          ///< the scenario's description ("" = none)
  nlohmann::ordered_json summary;   ///< summary.json's content (with "expectations" if any)
  nlohmann::ordered_json objects;   ///< objects.json's content (null: no victim sensor)
  std::string map_png;              ///< map.png's bytes ("" = no map)
  std::map<std::string, std::string> crops;  ///< crops/ files' bytes by name ("vision_3.png")
  /// (simulated s, wall s) through the run, for the timing plot; the first is (0, 0).
  std::vector<std::pair<double, double>> wall_by_sim;
};

/// The report's files: name under DIR → bytes.
struct ReportFiles {
  std::string html, markdown;
  std::string range_png;   ///< empty when no victim sensor ran
  std::string timing_png;
};

/// Builds the report. Throws std::runtime_error when PLplot cannot draw.
ReportFiles MakeReport(const ReportInputs& in);

/// The range plot: per victim, the range of each sensor's first confirmed detection.
cv::Mat RangePlot(const nlohmann::ordered_json& objects);
/// The timing plot: wall-clock against simulated time, and the real-time factor over the run.
cv::Mat TimingPlot(const std::vector<std::pair<double, double>>& wall_by_sim);

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace mjr::run
