#pragma once
// The small sensor interface of the simulation loop. The loop knows sensors only through
// it: each has a name, a period, and an Update() that reads the simulation state.

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mjr {

/// One output of a sensor, timestamped by the loop with the simulation time of Update().
struct SensorOutput {
  std::string kind;             ///< sensor type, e.g. "laser", "victim_sensor", "odometry"
  std::string robot;            ///< robot it is mounted on, "" if none
  nlohmann::ordered_json data;  ///< structured payload, written to the run log as is
  std::string text;             ///< native text form (e.g. USARSim's SEN line), "" = none
};

/// A sensor updated by the loop every period_s seconds of simulation time, first at t = 0.
class Sensor {
 public:
  virtual ~Sensor() = default;
  /// Unique name within a run, e.g. "r1/laser".
  virtual std::string name() const = 0;
  /// Update period in simulation seconds (> 0; rounded to whole time steps by the loop).
  virtual double period_s() const = 0;
  /// Reads the state at simulation time t_s (kinematics and camera poses are up to date)
  /// and returns zero or more outputs.
  virtual std::vector<SensorOutput> Update(const mjModel* m, const mjData* d, double t_s) = 0;
};

}  // namespace mjr
