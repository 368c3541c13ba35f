#pragma once
// The simulation loop: kinematic robots moved at a fixed time step, collisions detected
// with MuJoCo's collision pipeline, sensors updated at their own rates and publishing to the
// loop's SensorBus; the loop's own records (poses, waypoints, collisions) go to a RunLog
// with simulation-time stamps.

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot.h"
#include "sim/run_log.h"
#include "sim/sensor.h"

namespace mjr {

/// Options of the loop.
struct SimLoopOptions {
  double time_step_s = 0.02;   ///< fixed step, seconds, > 0
  double duration_s = 60.0;    ///< simulated time to run, seconds, >= 0
  double pose_period_s = 0.1;  ///< period of true-pose records, seconds (0 = every step)
  /// A contact counts as a collision when the robot's hull penetrates another geom by
  /// more than this, metres.
  double penetration_tolerance_m = 1e-3;

  /// Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

/// A robot drove into something and stopped.
struct CollisionRecord {
  double t_s = 0;  ///< simulation time of the step that was refused
  std::string robot;
  std::string other_geom;  ///< name of the geom hit ("" if unnamed)
  std::string other_body;  ///< name of its body ("world" for static world geoms)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< contact point, metres
  double depth_m = 0;                             ///< penetration of the refused step, metres
};

/// Per-robot figures at the end of a run.
struct RobotSummary {
  std::string name;
  double distance_m = 0;
  int waypoints_reached = 0;
  bool stopped = false;  ///< stopped by a collision
  bool path_finished = false;
  PlanarPose final_pose;
};

/// What a run did.
struct LoopResult {
  double simulated_s = 0;
  long steps = 0;
  bool interrupted = false;
  std::vector<CollisionRecord> collisions;
  std::vector<RobotSummary> robots;
  std::map<std::string, long> sensor_updates;  ///< by sensor name
  std::map<std::string, long> sensor_outputs;  ///< by sensor name
  /// Wall-clock seconds spent in each sensor's updates (its subscribers, the log among
  /// them, included), by sensor name. Not deterministic: for summaries, never for logs.
  std::map<std::string, double> sensor_wall_s;
};

/// Runs robots and sensors over one model. The model must have been prepared with
/// ConfigureRobotCollisions(). Non-copyable.
class SimLoop {
 public:
  SimLoop(const mjModel* m, mjData* d, std::vector<Robot> robots, SimLoopOptions options);
  SimLoop(const SimLoop&) = delete;
  SimLoop& operator=(const SimLoop&) = delete;

  /// Adds a sensor; sensors update in the order added. Throws std::invalid_argument for a
  /// period shorter than half a time step or a duplicate name.
  void AddSensor(std::unique_ptr<Sensor> sensor);

  /// The bus the sensors publish on; subscribe before Run().
  SensorBus& bus() { return bus_; }

  /// Runs from t = 0 to duration_s, writing the loop's records to `log` (may be null); the
  /// sensors' values go to bus() subscribers. Stops early,
  /// cleanly, when `stop` becomes true; calls `progress(t_s)` after every step if set.
  LoopResult Run(RunLog* log, const std::atomic<bool>* stop = nullptr,
                 const std::function<void(double)>& progress = {});

  const std::vector<Robot>& robots() const { return robots_; }

 private:
  void UpdateKinematics();
  // Checks contacts of the robots' current configuration in d; stops and records robots
  // that penetrate something. Returns true if any robot was newly stopped.
  bool CheckCollisions(double t_s, RunLog* log, LoopResult* result);
  void UpdateSensors(long step, double t_s, LoopResult* result);
  void WritePoses(double t_s, RunLog* log) const;

  const mjModel* model_;
  mjData* data_;
  std::vector<Robot> robots_;
  SimLoopOptions options_;
  struct Scheduled {
    std::unique_ptr<Sensor> sensor;
    long steps_per_update;
  };
  std::vector<Scheduled> sensors_;
  SensorBus bus_;
};

}  // namespace mjr
