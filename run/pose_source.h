#pragma once
// Where the run's mapping takes robot poses from: the simulator's truth or the robot's own
// odometry (sensor/odometry.h). One rule for ObjectMapping (detections, VictimSensor parts,
// the laser beam towards a detection) and MapRecorder (scans and paths): a true pose now,
// moved by the robot's odometry error at its latest reading.

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "sim/path.h"

namespace mjr {
class Robot;
class SensorBus;
}  // namespace mjr

namespace mjr::run {

/// The robot pose that detections and scans are placed from.
enum class PoseSource {
  kTrue,      ///< the simulator's true pose
  kOdometry,  ///< the robot's odometry (drifting)
};

/// "true" or "odometry".
inline std::string ToString(PoseSource s) { return s == PoseSource::kTrue ? "true" : "odometry"; }

/// A planar pose as a transform of W (rotation about z, no height).
Eigen::Isometry3d PlanarTransform(const PlanarPose& p);

/// The pose source of every robot of a run. With kOdometry it subscribes to
/// OdometryReading and keeps each robot's odometry error at its latest reading,
/// E = X_odom · X_true⁻¹ (a planar transform of W; X_true is the robot's base when the
/// reading is published, in the same tick), and moves any true pose of the robot (its base,
/// its laser, its camera) by E: the robot's own belief of where that is now, odometry's
/// drift carried, its staleness not. Before a robot's first reading, and with kTrue, E is
/// the identity (odometry starts at the true pose).
class PoseEstimator {
 public:
  /// `robots` (by index; must outlive this object) give the true base at each reading.
  PoseEstimator(SensorBus& bus, PoseSource source, const std::vector<Robot>& robots);

  PoseSource source() const { return source_; }
  /// E of robot i (by the index of `robots`).
  Eigen::Isometry3d Correction(size_t i) const;
  /// A true planar pose of robot i moved by its correction (through the transform even
  /// when that is the identity: the yaw comes back in (-π, π]).
  PlanarPose Apply(size_t i, const PlanarPose& true_pose) const;
  /// Robot i's base now, by the source.
  PlanarPose Base(size_t i) const;

 private:
  PoseSource source_;
  const std::vector<Robot>& robots_;
  std::vector<std::optional<Eigen::Isometry3d>> error_;  // by robot
};

}  // namespace mjr::run
