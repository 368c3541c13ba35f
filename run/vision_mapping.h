#pragma once
// The run layer's vision mapping: a bus subscriber that localises every vision detection
// from the true pose of the robot whose camera produced it (mapping/localisation.h: range
// from the box width, pinhole), feeds it to a Tracker (mapping/tracker.h), notes which true
// objects any camera showed (from the camera's labels), and at the end scores the tracks
// against the objects the scene placed (mapping/scoring.h) into DIR/objects.json.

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

class VisionMapping {
 public:
  /// Subscribes to VisionDetections and CameraFrame on `bus`. `robots` (the loop's, by
  /// index as `configs`) give the pose at each detection; both must outlive this object.
  VisionMapping(SensorBus& bus, const std::vector<scenes::RobotConfig>& configs,
                const std::vector<Robot>& robots);

  /// The true objects of the scene: victims' heads (family face_frontal) and hands (hand),
  /// chairs, plants; positions from `d` (static objects).
  static std::vector<mapping::TrueObject> TrueObjects(const mjModel* m, const mjData* d);

  /// Scores the tracks against `truth`: objects.json's content.
  nlohmann::ordered_json Result(const std::vector<mapping::TrueObject>& truth) const;
  /// Totals for summary.json: victims found, false reports, median error.
  static nlohmann::ordered_json Totals(const nlohmann::ordered_json& result);

  long detections() const { return detections_; }

 private:
  const std::vector<scenes::RobotConfig>& configs_;
  const std::vector<Robot>& robots_;
  mapping::Tracker tracker_;
  long detections_ = 0;
  /// By object name: frames (over all cameras) whose labels show its head or hand, or the
  /// object, with a visible box at least 20 pixels on its longer side, and the nearest such
  /// view's distance.
  std::map<std::string, std::pair<long, double>> in_view_;
};

}  // namespace mjr::run
