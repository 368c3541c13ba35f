#pragma once
// Camera descriptions, intrinsics and frame conventions shared by the renderer and labels.
//
// Frames (Drake monogram notation): W world (MuJoCo's, z up); C camera in OpenCV's
// convention: x right, y down, z forward along the optical axis. X_WC is the pose of C in W.
// Pixel (u, v) has its top-left corner at (u, v) and its centre at (u + 0.5, v + 0.5); row 0
// is the top of the image.

#include <Eigen/Geometry>

#include <optional>
#include <string>

#include <mujoco/mujoco.h>

namespace mjr {

/// Pinhole intrinsics of a rendered image (square pixels, principal point at the centre).
struct CameraIntrinsics {
  int width = 0;        ///< pixels
  int height = 0;       ///< pixels
  double fx = 0;        ///< focal length, pixels
  double fy = 0;        ///< focal length, pixels
  double cx = 0;        ///< principal point, pixels (continuous coordinates)
  double cy = 0;        ///< principal point, pixels
  double fovy_deg = 0;  ///< vertical field of view, degrees
  double near_m = 0;    ///< near clipping plane, metres
  double far_m = 0;     ///< far clipping plane, metres

  /// Horizontal field of view, degrees.
  double fovx_deg() const;
  /// Projects a point in C to continuous pixel coordinates. Precondition: z > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_C) const;
};

/// Makes intrinsics for an image of width x height with vertical FOV fovy_deg.
CameraIntrinsics MakeIntrinsics(int width, int height, double fovy_deg, double near_m,
                                double far_m);

/// Vertical FOV (degrees) that gives `hfov_deg` horizontally at width x height.
double VerticalFovFromHorizontal(double hfov_deg, int width, int height);

/// Where to render from: a named camera of the model, or a free pose.
struct CameraSpec {
  /// Named camera of the model; when empty, the free pose below is used.
  std::optional<std::string> name;
  /// Free pose: camera centre in W, metres.
  Eigen::Vector3d p_WC{0, 0, 1};
  /// Free pose: heading about world z from +x, degrees (counter-clockwise seen from above).
  double yaw_deg = 0;
  /// Free pose: elevation of the optical axis, degrees, positive looks up. |pitch| < 90.
  double pitch_deg = 0;
  /// Vertical FOV override, degrees; the named camera's (or the model's) FOV when unset.
  std::optional<double> fovy_deg;
};

/// X_WC for a free pose (yaw, pitch; no roll).
Eigen::Isometry3d FreeCameraPose(const Eigen::Vector3d& p_WC, double yaw_deg, double pitch_deg);

/// Converts MuJoCo's OpenGL camera (pos, forward, up) to X_WC in the OpenCV convention.
Eigen::Isometry3d PoseFromGlCamera(const mjvGLCamera& cam);

}  // namespace mjr
