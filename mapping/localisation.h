#pragma once
// Localising a detection: range from the box width and the object's physical width
// (stadiometry, the dissertation's section 6.4.1), bearing from the box centre and the
// field of view (its equation 6.3), and the position in the world plane from the camera's
// pose (its section 6.4.3). Plain geometry on numbers: no rendering, no log.
//
// Frames: the world W is z-up, yaw counter-clockwise from +x. A bearing is the angle of a
// ray from the optical axis, positive to the left (counter-clockwise seen from above), as
// pan is. Image columns grow to the right, rows down; pixel centres are at integer + 0.5.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mjr::mapping {

/// A pinhole camera's image size and horizontal field of view.
struct CameraGeometry {
  int width_px = 400;
  int height_px = 300;
  double hfov_rad = 0.785398163397448;  ///< 45 degrees

  /// Focal length in pixels: (width / 2) / tan(hfov / 2) (square pixels).
  double FocalPx() const;
  /// Throws std::invalid_argument for a non-positive size or a FOV outside (0, pi).
  void Validate() const;
};

/// How the range follows from the box width.
enum class RangeModel {
  kPinhole,      ///< d = f w / w_px: exact for an object across the optical axis (default)
  kArc,          ///< the dissertation's (6.1): d = w / alpha, alpha = (w_px / W) hfov
  kStadiometry,  ///< the dissertation's (6.2): d = w / (2 tan(alpha / 2)), alpha as in (6.1)
};

/// "pinhole", "arc" or "stadiometry"; throws std::invalid_argument otherwise.
RangeModel ParseRangeModel(const std::string& name);

/// What a range measures.
enum class RangeKind {
  kLineOfSight,  ///< along the ray from the camera centre (arc, stadiometry, laser)
  kDepth,        ///< along the optical axis (pinhole from the box width, the depth image)
};

/// The kind of range each model gives: kDepth for kPinhole, kLineOfSight otherwise.
RangeKind KindOf(RangeModel model);

/// Range to an object of physical width `width_m` whose image is `box_w_px` pixels wide,
/// metres, of the kind KindOf(model). Throws std::invalid_argument for a width <= 0.
double RangeFromWidth(double box_w_px, double width_m, const CameraGeometry& camera,
                      RangeModel model = RangeModel::kPinhole);

/// Bearing of image column `x_px` (a box centre: x + w / 2) from the optical axis, radians,
/// positive to the left: atan((W / 2 - x) / f).
double BearingOfColumn(double x_px, const CameraGeometry& camera);
/// The dissertation's (6.3): (hfov / W) (W / 2 - x), linear in the column.
double BearingOfColumnLinear(double x_px, const CameraGeometry& camera);
/// Elevation of image row `y_px` above the optical axis, radians, positive up:
/// atan((H / 2 - y) / f).
double ElevationOfRow(double y_px, const CameraGeometry& camera);

/// Where the camera is and looks, in the world plane.
struct CameraPose2d {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< camera centre, metres
  double yaw_rad = 0;    ///< optical axis heading: robot yaw + pan
  double tilt_rad = 0;   ///< optical axis elevation, positive up
};

/// Where the pan axis sits on the robot and how far ahead of it the camera centre is: the
/// robot asset's mast (scenes/robot_asset.h) has its pan axis 0.15 m ahead of the base
/// origin and the camera centre 0.05 m ahead of the axis, so that at pan 0 the camera is
/// 0.2 m ahead (kCameraForward).
struct PanHead {
  double axis_forward_m = 0.15;
  double camera_radius_m = 0.05;
};

/// The camera pose of a robot at (x, y, yaw) with its pan-tilt at (pan, tilt).
CameraPose2d CameraPoseOf(double x_m, double y_m, double yaw_rad, double pan_rad, double tilt_rad,
                          const PanHead& head = {});

/// A located detection.
struct Location {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< in the world plane, metres
  double range_m = 0;          ///< line of sight from the camera centre, metres
  double ground_range_m = 0;   ///< horizontal distance from the camera centre, metres
  double bearing_W_rad = 0;    ///< world heading of the ray from the camera centre
  double rise_m = 0;           ///< height of the point above the camera centre, metres
};

/// Locates a box centre at (cx, cy) pixels seen at range `range_m` of kind `kind`: the
/// ray's bearing and elevation from the pinhole model, plus the camera's yaw and tilt; the
/// horizontal part of the range along that bearing from the camera centre.
Location LocateDetection(double cx_px, double cy_px, double range_m, RangeKind kind,
                         const CameraGeometry& camera, const CameraPose2d& pose);

/// The physical width, metres, that a detection box of class `cls` spans (the width of its
/// training box: sensor/vision_sensor.h's classes), measured on generated data
/// (docs/mapping.md). Throws std::invalid_argument for a class without one.
double ClassWidthM(const std::string& cls);
/// The classes ClassWidthM knows.
std::vector<std::string> ClassesWithWidths();

}  // namespace mjr::mapping
