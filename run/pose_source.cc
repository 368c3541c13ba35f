#include "run/pose_source.h"

#include <cmath>

#include "sensor/odometry.h"
#include "sim/robot.h"
#include "sim/sensor.h"

namespace mjr::run {

Eigen::Isometry3d PlanarTransform(const PlanarPose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0);
  X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

PoseEstimator::PoseEstimator(SensorBus& bus, PoseSource source, const std::vector<Robot>& robots)
    : source_(source), robots_(robots), error_(robots.size()) {
  if (source_ != PoseSource::kOdometry) return;
  bus.Subscribe<sensor::OdometryReading>([this](const SensorStamp& s, const sensor::OdometryReading& r) {
    for (size_t i = 0; i < robots_.size(); ++i) {
      if (robots_[i].name() != s.robot) continue;
      error_[i] = PlanarTransform(r.pose) * PlanarTransform(robots_[i].state().base).inverse();
    }
  });
}

Eigen::Isometry3d PoseEstimator::Correction(size_t i) const {
  if (i >= error_.size() || !error_[i]) return Eigen::Isometry3d::Identity();
  return *error_[i];
}

PlanarPose PoseEstimator::Apply(size_t i, const PlanarPose& true_pose) const {
  const Eigen::Isometry3d X = Correction(i) * PlanarTransform(true_pose);
  return {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
}

PlanarPose PoseEstimator::Base(size_t i) const { return Apply(i, robots_.at(i).state().base); }

}  // namespace mjr::run
