#pragma once
// Where the run's mapping takes robot poses from: the simulator's truth or the robot's own
// odometry (sensor/odometry.h). Shared by ObjectMapping and MapRecorder.

#include <string>

namespace mjr::run {

/// The robot pose that detections and scans are placed from.
enum class PoseSource {
  kTrue,      ///< the simulator's true pose
  kOdometry,  ///< the robot's odometry (drifting)
};

/// "true" or "odometry".
inline std::string ToString(PoseSource s) { return s == PoseSource::kTrue ? "true" : "odometry"; }

}  // namespace mjr::run
