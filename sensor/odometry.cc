#include "sensor/odometry.h"

#include <cmath>
#include <stdexcept>

#include "common/yaml_reader.h"
#include "sim/run_log.h"

namespace mjr::sensor {

void OdometryOptions::Validate() const {
  RequireWithin("rate_hz", rate_hz, 1e-3, 1000);
  RequireWithin("trans_sigma_m_per_sqrt_m", trans_sigma_m_per_sqrt_m, 0, 10);
  RequireWithin("yaw_sigma_deg_per_sqrt_m", yaw_sigma_deg_per_sqrt_m, 0, 90);
  RequireWithin("yaw_sigma_deg_per_sqrt_deg", yaw_sigma_deg_per_sqrt_deg, 0, 90);
}

OdometryOptions OdometryOptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  const YamlMap m = reader.Map(node, "sensors.odometry",
                               {"rate_hz", "trans_sigma_m_per_sqrt_m", "yaw_sigma_deg_per_sqrt_m",
                                "yaw_sigma_deg_per_sqrt_deg"});
  OdometryOptions o;
  o.rate_hz = m.Double("rate_hz", o.rate_hz);
  o.trans_sigma_m_per_sqrt_m = m.Double("trans_sigma_m_per_sqrt_m", o.trans_sigma_m_per_sqrt_m);
  o.yaw_sigma_deg_per_sqrt_m = m.Double("yaw_sigma_deg_per_sqrt_m", o.yaw_sigma_deg_per_sqrt_m);
  o.yaw_sigma_deg_per_sqrt_deg =
      m.Double("yaw_sigma_deg_per_sqrt_deg", o.yaw_sigma_deg_per_sqrt_deg);
  m.Validate([&] { o.Validate(); });
  return o;
}

SensorType OdometrySensorType() {
  SensorType t = SensorTypeFor<OdometryOptions>(
      "odometry", [](const MountContext& c, const OdometryOptions& o) {
        return std::make_unique<Odometry>(*c.robot, o,
                                          Rng::Derive(c.seed, "odometry/" + c.config->name));
      });
  t.subscribe_log = [](SensorBus& bus, const SensorLogSink& sink) {
    bus.Subscribe<OdometryReading>([sink](const SensorStamp& s, const OdometryReading& r) {
      sink(s,
           {{"x", RoundTo(r.pose.x_m, 1e-4)},
            {"y", RoundTo(r.pose.y_m, 1e-4)},
            {"yaw_deg", RoundTo(r.pose.yaw_rad * 180.0 / M_PI, 1e-4)}},
           "");
    });
  };
  return t;
}

Odometry::Odometry(const RobotModel& robot, OdometryOptions options, Rng rng)
    : robot_(robot), config_(options), rng_(rng) {
  try {
    config_.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument("odometry '" + name() + "': " + e.what());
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
  const double sy_deg =
      std::sqrt(config_.yaw_sigma_deg_per_sqrt_m * config_.yaw_sigma_deg_per_sqrt_m * ds +
                config_.yaw_sigma_deg_per_sqrt_deg * config_.yaw_sigma_deg_per_sqrt_deg * dyaw_deg);
  if (sy_deg > 0) dyaw += rng_.Normal(0.0, sy_deg * M_PI / 180.0);
  // Compose onto the odometry pose.
  const double oc = std::cos(odom_.yaw_rad), os = std::sin(odom_.yaw_rad);
  odom_.x_m += oc * dx - os * dy;
  odom_.y_m += os * dx + oc * dy;
  odom_.yaw_rad = WrapAngle(odom_.yaw_rad + dyaw);
  last_true_ = now;
  return odom_;
}

void Odometry::Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) {
  out.Publish(OdometryReading{Advance(d)});
}

}  // namespace mjr::sensor
