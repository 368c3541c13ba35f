#pragma once
// The run layer's object mapping: bus subscribers that turn both victim sensors' outputs
// into tracks the same way, and score them against the objects the scene placed.
// - Vision: every detection localised from the true pose of the robot whose camera made it
//   (mapping/localisation.h: pinhole range from the box width), tracked by class family.
// - VictimSensor: every reported part placed in the world from the pose of the phase that
//   located it (VictimPart::X_WS), clustered into victims by the same Tracker.
// The cameras' labels record which objects were ever in view. At the end both are scored
// (mapping/scoring.h) and compared per victim: DIR/objects.json and DIR/comparison.md.

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/yaml_reader.h"
#include "mapping/localisation.h"
#include "mapping/scoring.h"
#include "mapping/tracker.h"
#include "run/pose_source.h"
#include "scenes/robots_config.h"
#include "sensor/victim_sensor.h"
#include "sensor/vision_sensor.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::run {

/// The range that places a vision detection along its ray.
enum class RangeSource {
  kWidth,  ///< from the box width and the class's physical width (the dissertation's 6.4.1)
  kDepth,  ///< the camera's depth image at the box centre (needs camera labels)
  kLaser,  ///< the laser beam towards the object (needs the laser; misses what it passes over)
};

/// The scenario's `mapping:` section, every key optional:
///   mapping:
///     pose: true            # true | odometry
///     range: width          # width | depth | laser
///     width_model: pinhole  # pinhole | arc | stadiometry (mapping/localisation.h)
///     size_gate: 0          # > 0: drop a detection whose width range and depth range
///                           #      differ by more than this share of the depth range
///     size_gate_classes: [face_frontal, face_left, face_right, face_lying, hand]
///                           # the classes it checks: those of a tight physical width
///                           # (plants vary by a factor of 1.7, chairs by design)
///     height_gate: {}       # class: [min, max]: drop a detection of the class whose point
///                           #   (by the depth image, else by its width) lies outside these
///                           #   heights above the ground, metres; e.g. upright faces
///                           #   {face_frontal: [0.5, 2.2]}: a head is not at a tyre's height
///     confirm_after: 3      # frames with a detection that confirm a track
///     hit_ratio: 0          # > 0: a vision track is an object only while it was detected
///                           #   in at least this share of the examined frames that showed
///                           #   its place (in the image, big enough for the detector's
///                           #   window, not hidden in the depth image), once 10 did
///     cell_m: 0.1           # occupancy grid cell, metres (the map)
///     crops: true           # keep the image crop of each track's best detection
struct MappingOptions {
  PoseSource pose = PoseSource::kTrue;
  RangeSource range = RangeSource::kWidth;
  mapping::RangeModel width_model = mapping::RangeModel::kPinhole;
  double size_gate = 0;  ///< share, [0, 10]; 0 = off
  std::vector<std::string> size_gate_classes = {"face_frontal", "face_left", "face_right",
                                                "face_lying", "hand"};
  /// Heights above the ground, metres, that a detection of the class may lie at
  /// (min < max); classes not listed are not checked.
  std::map<std::string, std::pair<double, double>> height_gate;
  int confirm_after = 3; ///< [1, 100]
  double hit_ratio = 0;    ///< [0, 1]; 0 = off
  double cell_m = 0.1;   ///< [0.01, 1]
  bool crops = true;

  /// Throws OptionError naming the first bad value.
  void Validate() const;
  /// Reads the section (null = defaults). Throws the reader's error at the bad value.
  static MappingOptions FromYaml(const YamlReader& reader, const YAML::Node& node);
};

/// "width", "depth" or "laser".
std::string ToString(RangeSource s);

class ObjectMapping {
 public:
  /// Subscribes on `bus` to VisionDetections (when `vision`), VictimReport (when
  /// `victim_sensor`), CameraFrame, LaserScan and OdometryReading. `robots` (the loop's, by
  /// index as `configs`) give the pose at each detection, `m` and `d` the laser sites'
  /// poses; all must outlive this object.
  ObjectMapping(SensorBus& bus, const mjModel* m, const mjData* d,
                const std::vector<scenes::RobotConfig>& configs, const std::vector<Robot>& robots,
                bool vision, bool victim_sensor, MappingOptions options = {});

  /// The true objects of the scene, positions from `d` (static objects): victims (family
  /// face_frontal; p_W the head, parts every part's centre), hands (hand), chairs, plants.
  static std::vector<mapping::TrueObject> TrueObjects(const mjModel* m, const mjData* d);

  /// objects.json's content: {"vision": {objects, false_tracks, rejected, tracks},
  /// "victim_sensor": {...}, "comparison": [per victim]} (sections of sensors not mounted
  /// left out).
  nlohmann::ordered_json Result(const std::vector<mapping::TrueObject>& truth) const;
  /// Totals for summary.json: per sensor and family, found, in view, false reports, median
  /// error.
  static nlohmann::ordered_json Totals(const nlohmann::ordered_json& result);
  /// The comparison table in the layout of the dissertation's Figure 6.8: per victim, the
  /// range of the first confirmed detection and the final position error of each sensor,
  /// the better one starred; totals below.
  static std::string ComparisonMarkdown(const nlohmann::ordered_json& result);
  /// The same as CSV: victim, in_view_frames, then per mounted sensor found, confirmed_t,
  /// robot, range_m, error_m (empty where not found).
  static std::string ComparisonCsv(const nlohmann::ordered_json& result);
  /// comparison.json: {"match_radius_m", "victims": [the comparison rows], "totals"}.
  static nlohmann::ordered_json ComparisonJson(const nlohmann::ordered_json& result);

  /// PNG bytes of the crop of each confirmed track's best detection, by file name under
  /// DIR/crops/ ("vision_<track>.png", "victim_sensor_<track>.png"); Result() names them.
  std::map<std::string, std::string> CropPngs() const;

  const mapping::Tracker& vision_tracker() const { return tracker_; }
  const mapping::Tracker& victim_sensor_tracker() const { return vs_tracker_; }
  const MappingOptions& options() const { return options_; }

 private:
  /// Every range a vision sighting had, for comparing the sources (0 = not available).
  struct RangeSample {
    int track = 0;
    Eigen::Vector2d camera_W = Eigen::Vector2d::Zero();
    double width_m = 0, depth_m = 0, laser_m = 0;  ///< ground ranges along the ray
  };
  /// The latest laser scan of a robot, with its origin in W (by the pose source).
  struct LaserView {
    Eigen::Vector2d origin_W = Eigen::Vector2d::Zero();
    double yaw_rad = 0;
    double angle_min_rad = 0, angle_step_rad = 0, max_range_m = 0;
    std::vector<double> ranges_m;
  };
  /// The latest camera frame of a robot: its index, RGB and depth (when labels are on).
  struct LastFrame {
    long index = -1;
    cv::Mat rgb, depth_m;
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
    double fx = 0, fy = 0, cx = 0, cy = 0;
  };

  size_t RobotIndex(const std::string& robot) const;
  void OnVision(const SensorStamp& s, const sensor::VisionDetections& v);
  /// Counts this examined frame of robot `i` as a view of every vision track whose place it
  /// showed, and a hit of those in `hit` (the hit ratio).
  void CountViews(size_t i, const sensor::VisionDetections& v, const std::set<int>& hit, double t_s);
  void OnVictimReport(const SensorStamp& s, const sensor::VictimReport& r);
  /// Keeps `crop` for track `id` of `tracker` when its latest sighting is now its best, or
  /// when the track has no crop yet.
  void KeepCrop(const mapping::Tracker& tracker, int id, const std::string& sensor,
                const cv::Mat& crop);
  nlohmann::ordered_json Section(const mapping::Tracker& tracker, const std::string& sensor,
                                 const std::vector<mapping::TrueObject>& truth) const;
  /// The vision samples of the tracks `score` matched (score of the vision tracker).
  nlohmann::ordered_json RangeSources(const mapping::ScoreResult& score,
                                      const std::vector<mapping::TrueObject>& truth) const;

  const mjModel* model_;
  const mjData* data_;
  const std::vector<scenes::RobotConfig>& configs_;
  const std::vector<Robot>& robots_;
  bool vision_, victim_sensor_;
  MappingOptions options_;
  PoseEstimator poses_;  // the pose source (run/pose_source.h)
  std::vector<std::optional<LaserView>> laser_;            // by robot
  std::vector<LastFrame> frames_;                          // by robot
  std::vector<RangeSample> samples_;
  long gated_ = 0;  // vision detections dropped by the size gate
  long height_gated_ = 0;  // vision detections dropped by the height gate
  std::map<std::string, cv::Mat> crops_;  // by file name: BGR crops of best detections
  std::vector<std::pair<double, int>> track_z_;  // by vision track id - 1: sum of heights, count
  mapping::Tracker tracker_;     // vision
  mapping::Tracker vs_tracker_;  // VictimSensor parts
  std::map<std::string, double> widths_;  // physical box width by vision class
  /// By object name: frames (over all cameras) whose labels show its head or hand, or the
  /// object, with a visible box at least 20 pixels on its longer side, and the nearest such
  /// view's distance.
  std::map<std::string, std::pair<long, double>> in_view_;
};

}  // namespace mjr::run
