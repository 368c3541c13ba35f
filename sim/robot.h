#pragma once
// Kinematic robots in a MuJoCo model: a base on a free joint whose pose is set each step
// from a scripted path, and a pan-tilt camera mount on two hinge joints.
//
// Naming convention (shared with scenes/robot_asset.h), for a robot called <name>:
//   body  "robot:<name>"   the base (a labelled instance of class "robot"), free joint
//                          "<name>/root"; child bodies "<name>_pan" and "<name>_tilt"
//   hinge "<name>/pan"     about the base's z axis; positive turns the camera left
//   hinge "<name>/tilt"    about the pan body's y axis; the robot's tilt (positive looks
//                          up) is minus this joint's angle
//   camera "<name>/camera" in the tilt body, looking along the tilt body's +x
//   site  "<name>/laser"   laser scanner origin on the base, x forward, z up
// Geoms of the subtree with contype != 0 are the robot's collision hull.

#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/path.h"

namespace mjr {

/// Model names of a robot's elements (see the convention above).
struct RobotNames {
  static std::string Body(const std::string& robot) { return "robot:" + robot; }
  static std::string RootJoint(const std::string& robot) { return robot + "/root"; }
  static std::string PanJoint(const std::string& robot) { return robot + "/pan"; }
  static std::string TiltJoint(const std::string& robot) { return robot + "/tilt"; }
  static std::string Camera(const std::string& robot) { return robot + "/camera"; }
  static std::string LaserSite(const std::string& robot) { return robot + "/laser"; }
};

/// Indices of one robot's elements in a model, found by name.
struct RobotModel {
  std::string name;
  int body = -1;             ///< base body id
  int root_qpos = -1;        ///< qpos address of the free joint (x y z qw qx qy qz)
  int pan_qpos = -1;         ///< qpos address of the pan hinge, -1 if the robot has none
  int tilt_qpos = -1;        ///< qpos address of the tilt hinge, -1 if none
  int camera = -1;           ///< camera id, -1 if none
  int laser_site = -1;       ///< site id, -1 if none
  std::vector<int> geoms;    ///< every geom of the subtree
  std::vector<char> is_own;  ///< per model geom: 1 if it belongs to this robot

  /// Finds robot `name` in `m`. Throws std::invalid_argument naming what is missing.
  static RobotModel Find(const mjModel* m, const std::string& name);
  bool Owns(int geom) const { return geom >= 0 && is_own[geom] != 0; }
};

/// Full state of a robot at one instant.
struct RobotState {
  PlanarPose base;      ///< true base pose in W
  double pan_deg = 0;   ///< mount pan, degrees
  double tilt_deg = 0;  ///< mount tilt, degrees (positive up)
};

/// A robot following a scripted path and pan/tilt schedule; stops for good when blocked.
class Robot {
 public:
  Robot(const mjModel* m, const std::string& name, PathSpec path, PanTiltSchedule pan_tilt,
        PlanarPose start);

  /// Computes (without committing) the state at t_s + dt_s; arrivals are returned by
  /// Commit(). A stopped robot keeps its base pose but its mount still follows the schedule.
  void Propose(double t_s, double dt_s);
  /// Writes the proposed state (or the current one) into d->qpos.
  void WriteTo(mjData* d, bool proposed) const;
  /// Accepts the proposed state; returns the waypoints reached on the way.
  std::vector<int> Commit();
  /// Rejects the proposed base motion (the mount motion is kept) and stops the robot.
  void Block();

  const std::string& name() const { return model_.name; }
  const RobotModel& model() const { return model_; }
  const RobotState& state() const { return state_; }
  const PathFollower& follower() const { return follower_; }
  bool stopped() const { return stopped_; }
  /// True once the path is finished (or the robot was stopped).
  bool done() const { return stopped_ || follower_.finished(); }

 private:
  RobotModel model_;
  PanTiltSchedule pan_tilt_;
  PathFollower follower_;
  RobotState state_;
  std::optional<PathFollower> next_follower_;
  RobotState next_state_;
  std::vector<int> next_reached_;
  bool stopped_ = false;
};

/// Sets up collision filtering for kinematic robots: geoms not belonging to any robot get
/// contype 0 (so world geoms never collide with each other), planes and height fields get
/// conaffinity 0 (robots are never stopped by the floor). Call once after loading.
void ConfigureRobotCollisions(mjModel* m, const std::vector<const RobotModel*>& robots);

}  // namespace mjr
