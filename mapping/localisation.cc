#include "mapping/localisation.h"

#include <cmath>
#include <stdexcept>

namespace mjr::mapping {

double CameraGeometry::FocalPx() const { return 0.5 * width_px / std::tan(0.5 * hfov_rad); }

void CameraGeometry::Validate() const {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("camera geometry: image " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) + " must have positive sides");
  }
  if (!(hfov_rad > 0 && hfov_rad < M_PI)) {
    throw std::invalid_argument("camera geometry: hfov " + std::to_string(hfov_rad) +
                                " rad must be in (0, pi)");
  }
}

RangeModel ParseRangeModel(const std::string& name) {
  if (name == "pinhole") return RangeModel::kPinhole;
  if (name == "arc") return RangeModel::kArc;
  if (name == "stadiometry") return RangeModel::kStadiometry;
  throw std::invalid_argument("range model '" + name + "' (known: pinhole, arc, stadiometry)");
}

RangeKind KindOf(RangeModel model) {
  return model == RangeModel::kPinhole ? RangeKind::kDepth : RangeKind::kLineOfSight;
}

double RangeFromWidth(double box_w_px, double width_m, const CameraGeometry& camera,
                      RangeModel model) {
  camera.Validate();
  if (!(box_w_px > 0) || !(width_m > 0)) {
    throw std::invalid_argument("range from width: box " + std::to_string(box_w_px) +
                                " px and width " + std::to_string(width_m) +
                                " m must be positive");
  }
  const double alpha = box_w_px / camera.width_px * camera.hfov_rad;  // (6.1)'s angle
  switch (model) {
    case RangeModel::kPinhole:
      return camera.FocalPx() * width_m / box_w_px;
    case RangeModel::kArc:
      return width_m / alpha;
    case RangeModel::kStadiometry:
      return width_m / (2 * std::tan(0.5 * alpha));
  }
  throw std::invalid_argument("range from width: unknown model");
}

double BearingOfColumn(double x_px, const CameraGeometry& camera) {
  return std::atan((0.5 * camera.width_px - x_px) / camera.FocalPx());
}

double BearingOfColumnLinear(double x_px, const CameraGeometry& camera) {
  return camera.hfov_rad / camera.width_px * (0.5 * camera.width_px - x_px);
}

double ElevationOfRow(double y_px, const CameraGeometry& camera) {
  return std::atan((0.5 * camera.height_px - y_px) / camera.FocalPx());
}

CameraPose2d CameraPoseOf(double x_m, double y_m, double yaw_rad, double pan_rad, double tilt_rad,
                          const PanHead& head) {
  CameraPose2d c;
  const double heading = yaw_rad + pan_rad;
  c.p_W = Eigen::Vector2d(x_m, y_m) +
          head.axis_forward_m * Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad)) +
          head.camera_radius_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  c.yaw_rad = heading;
  c.tilt_rad = tilt_rad;
  return c;
}

Location LocateDetection(double cx_px, double cy_px, double range_m, RangeKind kind,
                         const CameraGeometry& camera, const CameraPose2d& pose) {
  camera.Validate();
  // The ray through the pixel in the camera frame (x forward, y left, z up), then tilted
  // and turned into the world.
  const double f = camera.FocalPx();
  Eigen::Vector3d ray(f, 0.5 * camera.width_px - cx_px, 0.5 * camera.height_px - cy_px);
  const double los = kind == RangeKind::kDepth ? range_m * ray.norm() / f : range_m;
  ray.normalize();
  const double ct = std::cos(pose.tilt_rad), st = std::sin(pose.tilt_rad);
  const Eigen::Vector3d tilted(ct * ray.x() - st * ray.z(), ray.y(), st * ray.x() + ct * ray.z());
  const double horizontal = std::hypot(tilted.x(), tilted.y());
  Location l;
  l.range_m = los;
  l.ground_range_m = los * horizontal;
  l.bearing_W_rad = pose.yaw_rad + std::atan2(tilted.y(), tilted.x());
  l.rise_m = los * tilted.z();
  l.p_W = pose.p_W + l.ground_range_m * Eigen::Vector2d(std::cos(l.bearing_W_rad),
                                                        std::sin(l.bearing_W_rad));
  return l;
}

namespace {

struct ClassWidth {
  const char* cls;
  double width_m;
};

// Median over the detections of each shipped cascade that match a counted positive (IoU
// >= 0.5; 47-83 per class, 80 positive images of the class's validation config, train
// worlds, seed 21) of the detection box's width times the object's depth over the focal
// length (docs/mapping.md gives the quartiles and the training boxes' figures).
constexpr ClassWidth kWidths[] = {
    {"face_frontal", 0.221}, {"face_left", 0.222}, {"face_right", 0.220}, {"face_lying", 0.218},
    {"hand", 0.150},         {"chair", 0.685},     {"plant", 0.714},
};

}  // namespace

double ClassWidthM(const std::string& cls) {
  for (const ClassWidth& w : kWidths) {
    if (cls == w.cls) return w.width_m;
  }
  throw std::invalid_argument("no physical width for class '" + cls + "'");
}

std::vector<std::string> ClassesWithWidths() {
  std::vector<std::string> out;
  for (const ClassWidth& w : kWidths) out.push_back(w.cls);
  return out;
}

}  // namespace mjr::mapping
