#pragma once
// The run layer's occupancy mapping: a bus subscriber that inserts every LaserScan into an
// OccupancyGrid from the pose of the laser that took it, records each robot's path, and
// draws the map (DIR/map.png) with the objects' estimated and true positions.
//
// Pose sources:
// - kTrue: the laser site's pose in the mjData the scan was cast in (site_xpos, and the
//   heading of the site's x axis projected on the ground plane); the path is the robot's
//   true base position.
// - kOdometry: the same true poses moved by the robot's odometry error at its latest
//   reading (run/pose_source.h's PoseEstimator, the rule ObjectMapping places detections
//   by): odometry's drift is carried, the age of the reading is not. Before a robot's first
//   reading the error is zero (odometry starts at the true pose).
// Path points are sampled at the robot's scans (a point equal to the previous one is not
// repeated), so a robot without a laser has no path.

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>
#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mapping/map_image.h"
#include "mapping/occupancy_grid.h"
#include "mapping/scoring.h"
#include "run/pose_source.h"
#include "scenes/robots_config.h"
#include "sim/path.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::sensor {
struct LaserScan;
}  // namespace mjr::sensor

namespace mjr::run {

/// Options of the map recorder.
struct MapRecorderOptions {
  mapping::OccupancyGridOptions grid;  ///< the grid (cell size, log-odds, thresholds)
  PoseSource pose = PoseSource::kTrue;
  mapping::MapImageOptions image;  ///< how MapPng() draws

  /// Throws std::invalid_argument naming the first bad field (of grid or image).
  void Validate() const;
};

/// Feeds an OccupancyGrid from the laser scans published on a SensorBus. Non-copyable (its
/// subscriptions point at it).
class MapRecorder {
 public:
  /// Subscribes on `bus` to LaserScan and, for PoseSource::kOdometry, OdometryReading.
  /// `d` is the data the sensors read (kinematics up to date at each publication);
  /// `robots` are the loop's robots, by index as `configs` (`m` checks their laser
  /// sites). `d`, `configs` and `robots` must outlive this object. Throws
  /// std::invalid_argument for bad options or when `configs` and `robots` do not name the
  /// same robots in the same order.
  MapRecorder(SensorBus& bus, const mjModel* m, const mjData* d,
              const std::vector<scenes::RobotConfig>& configs, const std::vector<Robot>& robots,
              MapRecorderOptions options = {});
  MapRecorder(const MapRecorder&) = delete;
  MapRecorder& operator=(const MapRecorder&) = delete;

  /// The grid so far.
  const mapping::OccupancyGrid& grid() const { return grid_; }
  /// Base positions in W (metres) by robot name, one per inserted scan, by the pose source.
  const std::map<std::string, std::vector<Eigen::Vector2d>>& paths() const { return paths_; }
  /// Scans inserted so far.
  long scans_inserted() const { return grid_.scans(); }
  /// Scans skipped: from robots not in `configs` or without a laser site.
  long scans_skipped() const { return skipped_; }

  /// The drawing of the map: the paths and the given objects.
  mapping::MapDrawing Drawing(const std::vector<mapping::MapDrawing::Estimate>& estimates,
                              const std::vector<mapping::MapDrawing::True>& truth) const;
  /// DrawMap() of the grid and Drawing(estimates, truth), as PNG bytes (DIR/map.png); the
  /// same run gives the same bytes.
  std::string MapPng(const std::vector<mapping::MapDrawing::Estimate>& estimates,
                     const std::vector<mapping::MapDrawing::True>& truth) const;

  /// The true objects for the map, in the order given (so that indices match).
  static std::vector<mapping::MapDrawing::True> TruthOf(
      const std::vector<mapping::TrueObject>& truth);
  /// Every track of ObjectMapping::Result() (objects.json's content) as an estimate: sensor
  /// "vision" or "victim_sensor" from its section, its family, position and confirmation,
  /// and the index in `truth` of the object (by name) whose match it is ("track" of a found
  /// object), -1 for none. Each section lists its own objects (the VictimSensor's only the
  /// victims), so matches go by name.
  static std::vector<mapping::MapDrawing::Estimate> EstimatesOf(
      const nlohmann::ordered_json& result, const std::vector<mapping::MapDrawing::True>& truth);

 private:
  // Planar pose of the laser site of robot `i` in d.
  PlanarPose TrueLaserPose(size_t i) const;
  void OnScan(const SensorStamp& stamp, const sensor::LaserScan& scan);

  const mjData* data_;
  const std::vector<scenes::RobotConfig>& configs_;
  const std::vector<Robot>& robots_;
  MapRecorderOptions options_;
  mapping::OccupancyGrid grid_;
  std::map<std::string, std::vector<Eigen::Vector2d>> paths_;
  PoseEstimator poses_;  // the pose source (run/pose_source.h)
  long skipped_ = 0;
};

}  // namespace mjr::run
