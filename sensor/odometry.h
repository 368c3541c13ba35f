#pragma once
// Wheel odometry: integrates the robot's true motion between updates with random-walk
// drift, so the odometry pose drifts away from the true pose as the robot drives and turns.

#include <mujoco/mujoco.h>

#include <string>

#include "scenes/robots_config.h"
#include "sim/path.h"
#include "common/random.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// Odometry of one robot. Starts at the robot's true pose at its first update. Each update
/// takes the true motion since the last one, expressed in the previous true base frame
/// (forward dx, left dy, turn dyaw), adds noise and composes it onto the odometry pose:
///   dx' = dx + N(0, s_t^2 |ds|),  dy' = dy + N(0, s_t^2 |ds|),
///   dyaw' = dyaw + N(0, s_ym^2 |ds| + s_yd^2 |dyaw_deg|)  (s_y* in degrees),
/// with |ds| the distance driven: drift variances grow linearly with distance and rotation,
/// independently of the update rate.
class Odometry : public Sensor {
 public:
  Odometry(const RobotModel& robot, scenes::OdometryConfig config, Rng rng);

  std::string name() const override { return robot_.name + "/odometry"; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  std::vector<SensorOutput> Update(const mjModel* m, const mjData* d, double t_s) override;

  /// Advances from the true base pose in d; returns the odometry pose.
  const PlanarPose& Advance(const mjData* d);
  const PlanarPose& pose() const { return odom_; }
  /// True base pose of the robot in d (from its free joint).
  static PlanarPose TruePose(const RobotModel& robot, const mjData* d);

 private:
  RobotModel robot_;
  scenes::OdometryConfig config_;
  Rng rng_;
  bool started_ = false;
  PlanarPose last_true_, odom_;
};

}  // namespace mjr::sensor
