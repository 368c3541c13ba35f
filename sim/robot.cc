#include "sim/robot.h"

#include <cmath>
#include <stdexcept>
#include <tuple>

namespace mjr {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

int JointQpos(const mjModel* m, const std::string& name, int expected_type) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (j < 0) return -1;
  if (m->jnt_type[j] != expected_type) {
    throw std::invalid_argument("robot joint '" + name + "' has the wrong type");
  }
  return m->jnt_qposadr[j];
}

}  // namespace

RobotModel RobotModel::Find(const mjModel* m, const std::string& name) {
  RobotModel r;
  r.name = name;
  const std::string body = RobotNames::Body(name);
  r.body = mj_name2id(m, mjOBJ_BODY, body.c_str());
  if (r.body < 0) throw std::invalid_argument("robot '" + name + "': no body '" + body + "'");
  r.root_qpos = JointQpos(m, RobotNames::RootJoint(name), mjJNT_FREE);
  if (r.root_qpos < 0) {
    throw std::invalid_argument("robot '" + name + "': no free joint '" +
                                RobotNames::RootJoint(name) + "'");
  }
  r.pan_qpos = JointQpos(m, RobotNames::PanJoint(name), mjJNT_HINGE);
  r.tilt_qpos = JointQpos(m, RobotNames::TiltJoint(name), mjJNT_HINGE);
  r.camera = mj_name2id(m, mjOBJ_CAMERA, RobotNames::Camera(name).c_str());
  r.laser_site = mj_name2id(m, mjOBJ_SITE, RobotNames::LaserSite(name).c_str());
  // Every geom whose body lies in the base's subtree.
  r.is_own.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b]) {
      if (b == r.body) {
        r.is_own[g] = 1;
        r.geoms.push_back(g);
        break;
      }
    }
  }
  return r;
}

Robot::Robot(const mjModel* m, const std::string& name, PathSpec path, PanTiltSchedule pan_tilt,
             PlanarPose start)
    : model_(RobotModel::Find(m, name)),
      pan_tilt_(std::move(pan_tilt)),
      follower_(std::move(path), start) {
  pan_tilt_.Validate();
  state_.base = start;
  std::tie(state_.pan_deg, state_.tilt_deg) = pan_tilt_.At(0.0);
  next_state_ = state_;
}

void Robot::Propose(double t_s, double dt_s) {
  next_state_ = state_;
  next_reached_.clear();
  next_follower_.reset();
  if (!stopped_) {
    next_follower_ = follower_;
    next_reached_ = next_follower_->Step(dt_s);
    next_state_.base = next_follower_->pose();
  }
  std::tie(next_state_.pan_deg, next_state_.tilt_deg) = pan_tilt_.At(t_s + dt_s);
}

void Robot::WriteTo(mjData* d, bool proposed) const {
  const RobotState& s = proposed ? next_state_ : state_;
  mjtNum* q = d->qpos + model_.root_qpos;
  q[0] = s.base.x_m;
  q[1] = s.base.y_m;
  q[2] = 0;
  q[3] = std::cos(0.5 * s.base.yaw_rad);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(0.5 * s.base.yaw_rad);
  if (model_.pan_qpos >= 0) d->qpos[model_.pan_qpos] = s.pan_deg * kDegToRad;
  if (model_.tilt_qpos >= 0) d->qpos[model_.tilt_qpos] = -s.tilt_deg * kDegToRad;
}

std::vector<int> Robot::Commit() {
  state_ = next_state_;
  if (next_follower_) follower_ = *next_follower_;
  next_follower_.reset();
  return std::move(next_reached_);
}

void Robot::Block() {
  next_state_.base = state_.base;
  state_ = next_state_;
  next_follower_.reset();
  next_reached_.clear();
  stopped_ = true;
}

void ConfigureRobotCollisions(mjModel* m, const std::vector<const RobotModel*>& robots) {
  for (int g = 0; g < m->ngeom; ++g) {
    bool own = false;
    for (const RobotModel* r : robots) own = own || r->Owns(g);
    if (!own) m->geom_contype[g] = 0;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) {
      m->geom_conaffinity[g] = 0;
      m->geom_contype[g] = 0;
    }
  }
}

}  // namespace mjr
