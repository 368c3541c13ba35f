#pragma once
// The P2AT-like robot as an MJCF body: a skid-steer base about 0.6 m long and 0.5 m wide
// on four wheels, a mast with a pan-tilt head carrying the camera, and a laser scanner at
// the front. Element names follow sim/robot.h's convention, so sim::Robot finds them.

#include <Eigen/Core>

#include <string>

#include "scenes/mjcf.h"

namespace mjr::scenes {

/// Options of the robot body.
struct RobotAssetOptions {
  double camera_height_m = 0.5;   ///< camera centre above the ground, metres, in [0.3, 2]
  double camera_fovy_deg = 34.5;  ///< vertical FOV of the MuJoCo camera, degrees
  Eigen::Vector4d colour{0.75, 0.15, 0.1, 1};  ///< body paint (P2AT red)
  double laser_height_m = 0.32;                ///< scanner origin above the ground, metres

  /// Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

/// Dimensions of the robot, metres, for placement and tests.
struct RobotDimensions {
  static constexpr double kLength = 0.6;            ///< along x, bumper to bumper
  static constexpr double kWidth = 0.5;             ///< along y, over the wheels
  static constexpr double kGroundClearance = 0.04;  ///< hull bottom above the floor
  static constexpr double kCameraForward = 0.2;     ///< camera centre ahead of the base origin
  static constexpr double kLaserForward = 0.25;     ///< laser origin ahead of the base origin
};

/// Makes robot `name` (see sim::RobotNames) at the origin, facing +x, with a free joint.
/// Its collision hull is one invisible box over the footprint from kGroundClearance up to
/// the deck; wheels, mast and head are visual only (contype 0). Throws on bad options.
Body MakeRobotBody(const std::string& name, const RobotAssetOptions& options = {});

}  // namespace mjr::scenes
