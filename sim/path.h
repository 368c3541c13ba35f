#pragma once
// Scripted robot paths: waypoints followed by turning in place and driving straight, and
// pan/tilt schedules for the camera mount. Pure kinematics at a fixed time step; no MuJoCo.

#include <optional>
#include <utility>
#include <vector>

namespace mjr {

/// Planar pose of a robot base in the world W: position on the ground and heading.
struct PlanarPose {
  double x_m = 0;      ///< metres
  double y_m = 0;      ///< metres
  double yaw_rad = 0;  ///< heading about world z from +x, counter-clockwise, radians
};

/// One waypoint of a path.
struct Waypoint {
  double x_m = 0;  ///< target position, metres
  double y_m = 0;
  /// Heading to turn to (in place) once the position is reached, degrees; none = keep the
  /// heading of the approach. A waypoint at the current position with a heading is a pure
  /// turn in place.
  std::optional<double> heading_deg;
  double speed_mps = 0.5;  ///< driving speed on the leg towards this waypoint, m/s, > 0
  double dwell_s = 0;      ///< time to stand still after arriving (and turning), s, >= 0
};

/// A scripted path: legs of turn-towards, drive-straight, turn-to-heading, dwell.
struct PathSpec {
  std::vector<Waypoint> waypoints;
  bool loop = false;              ///< after the last waypoint start again at the first
  double turn_rate_deg_s = 60.0;  ///< turning speed in place, degrees/s, > 0

  /// Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

/// Follows a PathSpec deterministically. Copyable, so a caller can try a step on a copy
/// and keep it only if the move is allowed.
class PathFollower {
 public:
  PathFollower(PathSpec spec, PlanarPose start);

  /// Advances by dt_s seconds (>= 0). Returns the indices of the waypoints whose position
  /// was reached during this step, in order.
  std::vector<int> Step(double dt_s);

  const PlanarPose& pose() const { return pose_; }
  const PathSpec& spec() const { return spec_; }
  /// True once a non-looping path has completed its last dwell (or has no waypoints).
  bool finished() const { return phase_ == Phase::kDone; }
  /// Index of the waypoint currently being approached (or dwelt at).
  int target() const { return target_; }
  /// Total distance driven so far, metres.
  double distance_m() const { return distance_m_; }

 private:
  enum class Phase { kTurnToward, kDrive, kTurnToHeading, kDwell, kDone };
  // Turns towards `yaw` using at most `*time_s`; returns true once aligned.
  bool TurnTo(double yaw, double* time_s);

  PathSpec spec_;
  PlanarPose pose_;
  Phase phase_ = Phase::kTurnToward;
  int target_ = 0;
  double dwell_left_s_ = 0;
  double distance_m_ = 0;
};

/// One key of a pan/tilt schedule.
struct PanTiltKey {
  double t_s = 0;       ///< time of the key, seconds since the start of the run
  double pan_deg = 0;   ///< pan, degrees; positive turns the camera left (counter-clockwise)
  double tilt_deg = 0;  ///< tilt, degrees; positive looks up
};

/// Piecewise-linear pan/tilt over time; constant before the first key and after the last
/// (or repeating with period repeat_s, measured from the first key's time).
struct PanTiltSchedule {
  std::vector<PanTiltKey> keys;  ///< strictly increasing t_s; empty = pan 0, tilt 0
  std::optional<double> repeat_s;

  /// Throws std::invalid_argument naming the offending value.
  void Validate() const;
  /// (pan_deg, tilt_deg) at time t_s.
  std::pair<double, double> At(double t_s) const;
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double rad);

}  // namespace mjr
