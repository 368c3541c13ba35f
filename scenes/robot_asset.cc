#include "scenes/robot_asset.h"

#include <cmath>
#include <stdexcept>

#include "sim/robot.h"

namespace mjr::scenes {
namespace {

Geom Visual(const std::string& name, const std::string& type, std::vector<double> size,
            const Eigen::Vector3d& pos, const Eigen::Vector4d& rgba) {
  Geom g;
  g.name = name;
  g.type = type;
  g.size = std::move(size);
  g.pos = pos;
  g.rgba = rgba;
  g.contype = 0;
  g.conaffinity = 0;
  g.mass = 0.1;
  return g;
}

}  // namespace

void RobotAssetOptions::Validate() const {
  if (!(camera_height_m >= 0.3 && camera_height_m <= 2.0)) {
    throw std::invalid_argument("robot camera_height_m (" + std::to_string(camera_height_m) +
                                ") must be within [0.3, 2]");
  }
  if (!(camera_fovy_deg > 0 && camera_fovy_deg < 170)) {
    throw std::invalid_argument("robot camera_fovy_deg (" + std::to_string(camera_fovy_deg) +
                                ") must be within (0, 170)");
  }
  if (!(laser_height_m > RobotDimensions::kGroundClearance && laser_height_m < camera_height_m)) {
    throw std::invalid_argument("robot laser_height_m (" + std::to_string(laser_height_m) +
                                ") must be between the ground clearance and the camera height");
  }
}

Body MakeRobotBody(const std::string& name, const RobotAssetOptions& o) {
  o.Validate();
  const Eigen::Vector4d dark(0.12, 0.12, 0.12, 1), grey(0.5, 0.5, 0.52, 1);
  const std::string p = name + "/";
  Body base;
  base.name = RobotNames::Body(name);
  Joint root;
  root.name = RobotNames::RootJoint(name);
  root.type = "free";
  base.joints.push_back(root);

  // Collision hull: the footprint from the ground clearance to the deck (invisible).
  constexpr double kDeckZ = 0.28;
  const double clear = RobotDimensions::kGroundClearance;
  Geom hull;
  hull.name = p + "hull";
  hull.type = "box";
  hull.size = {RobotDimensions::kLength / 2, RobotDimensions::kWidth / 2, (kDeckZ - clear) / 2};
  hull.pos = Eigen::Vector3d(0, 0, (kDeckZ + clear) / 2);
  hull.rgba = Eigen::Vector4d(0, 0, 0, 0);
  hull.group = 3;
  hull.mass = 10;
  base.geoms.push_back(hull);

  // Visual body: chassis, four wheels, bumpers.
  base.geoms.push_back(
      Visual(p + "chassis", "box", {0.26, 0.165, 0.08}, Eigen::Vector3d(0, 0, 0.19), o.colour));
  for (int i = 0; i < 4; ++i) {
    const double x = (i < 2 ? 1 : -1) * 0.15, y = (i % 2 == 0 ? 1 : -1) * 0.205;
    Geom w = Visual(p + "wheel_" + std::to_string(i), "cylinder", {0.11, 0.045},
                    Eigen::Vector3d(x, y, 0.11), dark);
    w.quat = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    base.geoms.push_back(w);
  }
  base.geoms.push_back(
      Visual(p + "bumper_front", "box", {0.02, 0.16, 0.03}, Eigen::Vector3d(0.28, 0, 0.15), dark));
  base.geoms.push_back(
      Visual(p + "bumper_rear", "box", {0.02, 0.16, 0.03}, Eigen::Vector3d(-0.28, 0, 0.15), dark));

  // Laser scanner at the front of the deck.
  const double lx = RobotDimensions::kLaserForward;
  base.geoms.push_back(Visual(p + "laser_body", "box", {0.05, 0.05, 0.04},
                              Eigen::Vector3d(lx - 0.02, 0, o.laser_height_m - 0.045), grey));
  Site laser;
  laser.name = RobotNames::LaserSite(name);
  laser.pos = Eigen::Vector3d(lx, 0, o.laser_height_m);
  base.sites.push_back(laser);

  // Mast up to the pan-tilt head.
  const double cx = RobotDimensions::kCameraForward, h = o.camera_height_m;
  Geom mast = Visual(p + "mast", "cylinder", {0.015, (h - 0.06 - kDeckZ) / 2},
                     Eigen::Vector3d(cx - 0.05, 0, (h - 0.06 + kDeckZ) / 2), grey);
  base.geoms.push_back(mast);

  Body pan;
  pan.name = name + "_pan";
  pan.pos = Eigen::Vector3d(cx - 0.05, 0, h - 0.05);
  Joint pj;
  pj.name = RobotNames::PanJoint(name);
  pj.type = "hinge";
  pj.axis = Eigen::Vector3d::UnitZ();
  pan.joints.push_back(pj);
  pan.geoms.push_back(
      Visual(p + "pan_base", "cylinder", {0.035, 0.01}, Eigen::Vector3d(0, 0, 0), dark));

  Body tilt;
  tilt.name = name + "_tilt";
  tilt.pos = Eigen::Vector3d(0.05, 0, 0.05);  // camera centre: (cx, 0, h) in the base
  Joint tj;
  tj.name = RobotNames::TiltJoint(name);
  tj.type = "hinge";
  tj.axis = Eigen::Vector3d::UnitY();
  tilt.joints.push_back(tj);
  tilt.geoms.push_back(Visual(p + "camera_housing", "box", {0.03, 0.045, 0.03},
                              Eigen::Vector3d(-0.035, 0, 0), dark));
  Camera cam;
  cam.name = RobotNames::Camera(name);
  // MuJoCo cameras look along their -z with +y up: -z = body +x, +y = body +z.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(0, 0, 1);
  R.col(2) = Eigen::Vector3d(-1, 0, 0);
  cam.quat = Eigen::Quaterniond(R);
  cam.fovy_deg = o.camera_fovy_deg;
  tilt.cameras.push_back(cam);

  pan.children.push_back(std::move(tilt));
  base.children.push_back(std::move(pan));
  return base;
}

}  // namespace mjr::scenes
