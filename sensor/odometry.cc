#include "sensor/odometry.h"

#include <cmath>
#include <stdexcept>

#include "sim/run_log.h"

namespace mjr::sensor {

Odometry::Odometry(const RobotModel& robot, scenes::OdometryConfig config, Rng rng)
    : robot_(robot), config_(config), rng_(rng) {
  if (!(config_.rate_hz > 0) || !(config_.trans_sigma_m_per_sqrt_m >= 0) ||
      !(config_.yaw_sigma_deg_per_sqrt_m >= 0) || !(config_.yaw_sigma_deg_per_sqrt_deg >= 0)) {
    throw std::invalid_argument("odometry: rate must be > 0 and noise levels >= 0");
  }
}

PlanarPose Odometry::TruePose(const RobotModel& robot, const mjData* d) {
  const mjtNum* q = d->qpos + robot.root_qpos;
  PlanarPose p;
  p.x_m = q[0];
  p.y_m = q[1];
  // Yaw of the quaternion (w, x, y, z).
  p.yaw_rad = std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  return p;
}

const PlanarPose& Odometry::Advance(const mjData* d) {
  const PlanarPose now = TruePose(robot_, d);
  if (!started_) {
    started_ = true;
    last_true_ = now;
    odom_ = now;
    return odom_;
  }
  // True motion in the previous base frame.
  const double c = std::cos(last_true_.yaw_rad), s = std::sin(last_true_.yaw_rad);
  const double ex = now.x_m - last_true_.x_m, ey = now.y_m - last_true_.y_m;
  double dx = c * ex + s * ey, dy = -s * ex + c * ey;
  double dyaw = WrapAngle(now.yaw_rad - last_true_.yaw_rad);
  const double ds = std::hypot(dx, dy);
  const double dyaw_deg = std::abs(dyaw) * 180.0 / M_PI;
  // Noise whose variance grows with distance and rotation.
  const double st = config_.trans_sigma_m_per_sqrt_m * std::sqrt(ds);
  if (st > 0) {
    dx += rng_.Normal(0.0, st);
    dy += rng_.Normal(0.0, st);
  }
  const double sy_deg = std::sqrt(config_.yaw_sigma_deg_per_sqrt_m * config_.yaw_sigma_deg_per_sqrt_m * ds +
                                  config_.yaw_sigma_deg_per_sqrt_deg *
                                      config_.yaw_sigma_deg_per_sqrt_deg * dyaw_deg);
  if (sy_deg > 0) dyaw += rng_.Normal(0.0, sy_deg * M_PI / 180.0);
  // Compose onto the odometry pose.
  const double oc = std::cos(odom_.yaw_rad), os = std::sin(odom_.yaw_rad);
  odom_.x_m += oc * dx - os * dy;
  odom_.y_m += os * dx + oc * dy;
  odom_.yaw_rad = WrapAngle(odom_.yaw_rad + dyaw);
  last_true_ = now;
  return odom_;
}

std::vector<SensorOutput> Odometry::Update(const mjModel* m, const mjData* d, double t_s) {
  const PlanarPose& p = Advance(d);
  SensorOutput out;
  out.kind = "odometry";
  out.robot = robot_.name;
  out.data = {{"x", RoundTo(p.x_m, 1e-4)},
              {"y", RoundTo(p.y_m, 1e-4)},
              {"yaw_deg", RoundTo(p.yaw_rad * 180.0 / M_PI, 1e-4)}};
  return {out};
}

}  // namespace mjr::sensor
