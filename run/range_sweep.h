#pragma once
// The detection-range sweep (`mjrescue range-sweep`): a camera moves towards one victim along
// an approach line, from far to near in fixed steps, over worlds, lightings, postures and
// approach angles; at each distance the vision sensor's cascades run on the frame rendered
// at each resolution, and USARSim's VictimSensor (sensor/victim_sensor.h) casts one full
// cycle from the same pose. The result is P(detected | distance) per sensor, the distance
// at which each sensor still detects half the time, and the vision detection time per frame
// at each resolution (the dissertation's chapter 6: vision at 400 × 300 reaches a little
// beyond the VictimSensor's 6 m, at 1024 × 768 up to 10 m, for a few tens against several
// hundred milliseconds a frame).
//
// Config (YAML; every key optional, defaults shown; docs/range_sweep.md):
//   seed: 1                           # world seed of every job (and the noise streams)
//   worlds: [car_park, house, rubble] # names from ListWorlds()
//   lightings: [template]             # template (the world's seeded choice), sun, lamps,
//                                     # emergency
//   postures: [standing]              # victim postures (scenes/victim.h)
//   approach_deg: [0]                 # approach line against the victim's facing, degrees,
//                                     # [-180, 180]; positive = the camera to its left
//   distances: {from_m: 15, to_m: 1, step_m: 0.25}   # from_m > to_m > 0, step_m > 0
//   resolutions: [[400, 300], [1024, 768]]
//   victim: {height_m: 1.75}          # [1.5, 1.95]
//   camera: {height_m: 0.5, hfov_deg: 45, shadows: false, exposure: {...}}
//   vision: {cascades: [...], scale_factor: ..., ...}   # sensors.vision's keys, no every_n;
//                                     # cascades default to the shipped face cascades
//   victim_sensor: {range_m: 6, ...}  # sensors.victim_sensor's keys
// Unknown keys and bad values throw YamlError "file:line:column: message (value 'x')".
//
// Determinism: the rows depend only on the config (worlds built from the seed, noise streams
// derived from (seed, stream, cell index)), never on the number of workers or the clock;
// wall-clock figures are kept apart (RangeSweepTimings) and only the JSON and Markdown
// reports carry them.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "sensor/exposure.h"
#include "sensor/victim_sensor.h"
#include "sensor/vision_sensor.h"

namespace mjr::run {

/// The distances a camera stops at: from_m, from_m − step_m, … down to to_m (included when
/// the steps land on it within 1e-6 m).
struct SweepDistances {
  double from_m = 15;    ///< farthest, metres, (to_m, 1000]
  double to_m = 1;       ///< nearest, metres, > 0
  double step_m = 0.25;  ///< metres, > 0, at most 10000 stops

  /// Throws OptionError naming the first bad value ("from_m", "to_m", "step_m").
  void Validate() const;
  /// The stops, farthest first, each rounded to 1e-6 m.
  std::vector<double> Values() const;
};

/// One image size the vision sensor is swept at.
struct SweepResolution {
  int width = 400;   ///< pixels, [16, 4096]
  int height = 300;  ///< pixels, [16, 4096]
  /// "400x300".
  std::string Label() const;
};

/// Options of a range sweep (see the file comment for the YAML form).
struct RangeSweepConfig {
  std::string file;  ///< the file it was read from, for messages and the report ("" = code)
  uint64_t seed = 1;
  std::vector<std::string> worlds = {"car_park", "house", "rubble"};
  /// "template" (the world's seeded choice) or a lighting WorldOptions accepts.
  std::vector<std::string> lightings = {"template"};
  std::vector<std::string> postures = {"standing"};
  std::vector<double> approach_deg = {0};
  SweepDistances distances;
  std::vector<SweepResolution> resolutions = {{400, 300}, {1024, 768}};
  double victim_height_m = 1.75;  ///< [1.5, 1.95]
  double camera_height_m = 0.5;   ///< camera centre above the floor, metres, [0.1, 3]
  double camera_hfov_deg = 45;    ///< horizontal field of view at every resolution, (0, 170)
  bool shadows = false;           ///< render shadows (slow on llvmpipe; the camera's default)
  sensor::ExposureOptions exposure;  ///< the camera's auto-exposure, applied before detection
  /// The cascades and their detect parameters (every_n is not used). Default: the shipped
  /// face cascades with their shipped parameters.
  sensor::VisionOptions vision = DefaultVision();
  sensor::VictimSensorOptions victim_sensor;

  /// The vision options with the shipped cascades whose class starts with "face_".
  static sensor::VisionOptions DefaultVision();
  /// Throws OptionError naming the first bad value (worlds, lightings, postures,
  /// approach_deg, distances, resolutions, victim_height_m, camera_height_m,
  /// camera_hfov_deg, and the nested options).
  void Validate() const;
  /// Number of jobs: worlds × lightings × postures × approach angles.
  size_t JobCount() const;
};

/// Reads and validates a config file. Throws YamlError (file:line:column) or OptionError.
RangeSweepConfig LoadRangeSweepConfig(const std::filesystem::path& file);
/// Parses config text; `file` names it in messages and resolves cascade files. Throws
/// YamlError.
RangeSweepConfig ParseRangeSweepConfig(const std::string& yaml_text, const std::string& file);

/// One job: the victim of one posture in one world under one lighting, approached at one
/// angle. Jobs are numbered world-major: world, lighting, posture, approach.
struct SweepJob {
  size_t index = 0;
  std::string world, lighting, posture;
  double approach_deg = 0;
};

/// The jobs of a config in their fixed order.
std::vector<SweepJob> SweepJobs(const RangeSweepConfig& config);

/// Where a job put its victim and its approach line (all world frame W).
struct SweepPlacement {
  Eigen::Vector3d p_WV = Eigen::Vector3d::Zero();     ///< victim's footprint centre, metres
  double victim_yaw_deg = 0;                          ///< victim body yaw, degrees
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();     ///< head centre, metres
  double approach_heading_deg = 0;  ///< heading of the line from the head to the camera
  double facing_deg = 0;            ///< heading the victim faces (see docs/range_sweep.md)
  double clear_m = 0;   ///< free floor along the line from the victim, by the floor plan
  std::string lighting;  ///< the lighting the world was built with
};

/// The vision result of one frame at one resolution.
struct SweepVisionCell {
  bool detected = false;  ///< a detection's centre lies in the head's amodal box
  int detections = 0;     ///< detections of every cascade in the frame
  int head_w_px = 0, head_h_px = 0;  ///< head's amodal box (labels' bbox_full), pixels
};

/// One camera stop of one job.
struct SweepRow {
  size_t job = 0;
  double distance_m = 0;  ///< horizontal distance from the camera centre to the head centre
  /// The camera stands on free floor (or over the victim) and the first thing on the line
  /// of sight to the head centre is the victim. Stops out of view are not rendered and not
  /// counted in P(detected).
  bool in_view = false;
  std::vector<SweepVisionCell> vision;  ///< per resolution (empty when not in view)
  bool victim_sensor_detected = false;  ///< the cycle's report lists a part
  int victim_sensor_parts = 0;          ///< parts it lists
};

/// Wall-clock figures of one rendered frame.
struct FrameTiming {
  double distance_m = 0;  ///< the stop it was rendered at
  double render_ms = 0;   ///< rendering the RGB image and the head's labels, milliseconds
  double detect_ms = 0;   ///< every cascade on the grey image, milliseconds
};

/// Wall-clock figures: they vary from run to run and are reported apart from the rows.
struct RangeSweepTimings {
  std::vector<std::vector<FrameTiming>> frames;  ///< per resolution, in row order
  double wall_s = 0;     ///< whole sweep, seconds
  int workers = 1;       ///< worker threads that ran it
  std::string renderer;  ///< the EGL path and GL renderer of the first worker
};

/// A finished sweep.
struct RangeSweepResult {
  RangeSweepConfig config;
  std::vector<SweepJob> jobs;
  std::vector<SweepPlacement> placements;  ///< per job
  std::vector<SweepRow> rows;              ///< job-major, farthest stop first
  RangeSweepTimings timings;
};

/// Runs the sweep with `workers` threads (each with its own EGL context and models). The
/// rows are the same for any number of workers. `progress(done, total)` (optional) is called
/// after each camera stop, from one thread at a time. Throws std::invalid_argument /
/// OptionError for a bad config or worker count, WorldError when a world has no spot for
/// the victim, EglUnavailableError, MujocoError.
RangeSweepResult RunRangeSweep(const RangeSweepConfig& config, int workers,
                               const std::function<void(size_t, size_t)>& progress = {});

/// The sensors of a result in report order: "vision_<W>x<H>" per resolution, then
/// "victim_sensor".
std::vector<std::string> SweepSensorNames(const RangeSweepConfig& config);

/// P(detected | distance) of one sensor: per stop (farthest first), the stops in view and
/// those detected; p is unset where none was in view.
struct DetectionCurve {
  std::string sensor;
  std::vector<double> distance_m;
  std::vector<int> in_view, detected;
  std::vector<std::optional<double>> p;
  /// The largest distance with p >= 0.5; unset when there is none.
  std::optional<double> max_range_m;
};

/// The curve of every sensor, in SweepSensorNames order.
std::vector<DetectionCurve> DetectionCurves(const RangeSweepResult& result);

/// range_sweep.csv: a header, then one row per job and stop (no wall-clock values, so the
/// bytes depend only on the config).
std::string RangeSweepCsv(const RangeSweepResult& result);
/// range_sweep.json: the config, the jobs with their placements, the curves, the maximum
/// ranges and the timings.
nlohmann::ordered_json RangeSweepJson(const RangeSweepResult& result);
/// range_sweep.md: the same for a reader.
std::string RangeSweepMarkdown(const RangeSweepResult& result);
/// range_sweep.png: P(detected | distance) of every sensor on the left, the median
/// detection time per frame at each resolution against distance on the right; 8-bit BGR.
cv::Mat RangeSweepPlot(const RangeSweepResult& result);

/// Writes range_sweep.{csv,json,md,png} into `dir` (created when missing), all or nothing.
/// Throws OutputError.
void WriteRangeSweep(const std::filesystem::path& dir, const RangeSweepResult& result);

}  // namespace mjr::run
