#pragma once
// Wheel odometry: integrates the robot's true motion between updates with random-walk
// drift, so the odometry pose drifts away from the true pose as the robot drives and turns.

#include <mujoco/mujoco.h>

#include <string>

#include "common/random.h"
#include "sensor/sensor_registry.h"
#include "sim/path.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// Options of wheel odometry (`sensors: odometry:` in a scenario):
///   odometry: {rate_hz: 10, trans_sigma_m_per_sqrt_m: 0.02,
///              yaw_sigma_deg_per_sqrt_m: 0.5, yaw_sigma_deg_per_sqrt_deg: 0.1}
struct OdometryOptions {
  double rate_hz = 10;                      ///< updates per simulated second, [0.001, 1000]
  double trans_sigma_m_per_sqrt_m = 0.02;   ///< position random walk: std after 1 m, [0, 10] m
  double yaw_sigma_deg_per_sqrt_m = 0.5;    ///< heading drift per sqrt(metre driven), [0, 90] deg
  double yaw_sigma_deg_per_sqrt_deg = 0.1;  ///< heading drift per sqrt(degree turned), [0, 90] deg

  /// Throws OptionError naming the first bad value.
  void Validate() const;
  /// Reads the keys above from `node` (null = defaults) and validates them.
  static OdometryOptions FromYaml(const YamlReader& reader, const YAML::Node& node);
};

/// One odometry reading: the drifting pose estimate in W.
struct OdometryReading {
  PlanarPose pose;
};

/// The registry entry "odometry"; logs {x, y, yaw_deg} (0.1 mm and 1e-4 degree steps).
SensorType OdometrySensorType();

/// Odometry of one robot. Starts at the robot's true pose at its first update. Each update
/// takes the true motion since the last one, expressed in the previous true base frame
/// (forward dx, left dy, turn dyaw), adds noise and composes it onto the odometry pose:
///   dx' = dx + N(0, s_t^2 |ds|),  dy' = dy + N(0, s_t^2 |ds|),
///   dyaw' = dyaw + N(0, s_ym^2 |ds| + s_yd^2 |dyaw_deg|)  (s_y* in degrees),
/// with |ds| the distance driven: drift variances grow linearly with distance and rotation,
/// independently of the update rate.
class Odometry : public Sensor {
 public:
  Odometry(const RobotModel& robot, OdometryOptions options, Rng rng);

  std::string name() const override { return robot_.name + "/odometry"; }
  std::string kind() const override { return "odometry"; }
  std::string robot() const override { return robot_.name; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  /// Publishes one OdometryReading.
  void Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) override;

  /// Advances from the true base pose in d; returns the odometry pose.
  const PlanarPose& Advance(const mjData* d);
  const PlanarPose& pose() const { return odom_; }
  /// True base pose of the robot in d (from its free joint).
  static PlanarPose TruePose(const RobotModel& robot, const mjData* d);

 private:
  RobotModel robot_;
  OdometryOptions config_;
  Rng rng_;
  bool started_ = false;
  PlanarPose last_true_, odom_;
};

}  // namespace mjr::sensor
