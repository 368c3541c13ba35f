#pragma once
// The run layer's object mapping: bus subscribers that turn both victim sensors' outputs
// into tracks the same way, and score them against the objects the scene placed.
// - Vision: every detection localised from the true pose of the robot whose camera made it
//   (mapping/localisation.h: pinhole range from the box width), tracked by class family.
// - VictimSensor: every reported part placed in the world from the pose of the phase that
//   located it (VictimPart::X_WS), clustered into victims by the same Tracker.
// The cameras' labels record which objects were ever in view. At the end both are scored
// (mapping/scoring.h) and compared per victim: DIR/objects.json and DIR/comparison.md.

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "mapping/scoring.h"
#include "mapping/tracker.h"
#include "scenes/robots_config.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::run {

class ObjectMapping {
 public:
  /// Subscribes on `bus` to VisionDetections (when `vision`), VictimReport (when
  /// `victim_sensor`) and CameraFrame. `robots` (the loop's, by index as `configs`) give the
  /// pose at each detection; both must outlive this object.
  ObjectMapping(SensorBus& bus, const std::vector<scenes::RobotConfig>& configs,
                const std::vector<Robot>& robots, bool vision, bool victim_sensor);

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

 private:
  nlohmann::ordered_json Section(const mapping::Tracker& tracker,
                                 const std::vector<mapping::TrueObject>& truth) const;

  const std::vector<scenes::RobotConfig>& configs_;
  const std::vector<Robot>& robots_;
  bool vision_, victim_sensor_;
  mapping::Tracker tracker_;     // vision
  mapping::Tracker vs_tracker_;  // VictimSensor parts
  std::map<std::string, double> widths_;  // physical box width by vision class
  /// By object name: frames (over all cameras) whose labels show its head or hand, or the
  /// object, with a visible box at least 20 pixels on its longer side, and the nearest such
  /// view's distance.
  std::map<std::string, std::pair<long, double>> in_view_;
};

}  // namespace mjr::run
