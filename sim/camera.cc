#include "sim/camera.h"

#include <cmath>

namespace mjr {

double CameraIntrinsics::fovx_deg() const {
  return 2.0 * std::atan(0.5 * width / fx) * 180.0 / M_PI;
}

Eigen::Vector2d CameraIntrinsics::Project(const Eigen::Vector3d& p_C) const {
  return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
}

CameraIntrinsics MakeIntrinsics(int width, int height, double fovy_deg, double near_m,
                                double far_m) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fovy_deg = fovy_deg;
  k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.near_m = near_m;
  k.far_m = far_m;
  return k;
}

double VerticalFovFromHorizontal(double hfov_deg, int width, int height) {
  const double t = std::tan(0.5 * hfov_deg * M_PI / 180.0) * height / width;
  return 2.0 * std::atan(t) * 180.0 / M_PI;
}

Eigen::Isometry3d FreeCameraPose(const Eigen::Vector3d& p_WC, double yaw_deg, double pitch_deg) {
  const double a = yaw_deg * M_PI / 180.0, e = pitch_deg * M_PI / 180.0;
  // Same formulas MuJoCo uses for its free camera (azimuth = yaw, elevation = pitch).
  const Eigen::Vector3d forward(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  const Eigen::Vector3d up(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
  Eigen::Matrix3d R_WC;
  R_WC.col(2) = forward;                         // optical axis
  R_WC.col(1) = -up;                             // image y points down
  R_WC.col(0) = R_WC.col(1).cross(R_WC.col(2));  // x = y cross z: image right
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = p_WC;
  return X_WC;
}

Eigen::Isometry3d PoseFromGlCamera(const mjvGLCamera& cam) {
  Eigen::Vector3d fwd(cam.forward[0], cam.forward[1], cam.forward[2]);
  Eigen::Vector3d up(cam.up[0], cam.up[1], cam.up[2]);
  fwd.normalize();
  up = (up - up.dot(fwd) * fwd).normalized();
  Eigen::Matrix3d R_WC;
  R_WC.col(2) = fwd;
  R_WC.col(1) = -up;
  R_WC.col(0) = R_WC.col(1).cross(R_WC.col(2));
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(cam.pos[0], cam.pos[1], cam.pos[2]);
  return X_WC;
}

}  // namespace mjr
