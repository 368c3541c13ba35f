#pragma once
// The small sensor interface of the simulation loop, and the bus its outputs travel on.
// The loop knows sensors only through Sensor: each has a name, a period, and an Update()
// that reads the simulation state and publishes typed values (a LaserScan, a CameraFrame,
// ...). Consumers (the run log, mapping, scoring) subscribe to the types they need; none of
// them is known here.

#include <mujoco/mujoco.h>

#include <functional>
#include <string>
#include <typeindex>
#include <unordered_map>
#include <vector>

namespace mjr {

/// What the loop stamps on every published value.
struct SensorStamp {
  double t_s = 0;      ///< simulation time of the update, seconds
  std::string sensor;  ///< sensor name, unique within a run, e.g. "r1/laser"
  std::string kind;    ///< sensor type, e.g. "laser", "victim_sensor", "odometry"
  std::string robot;   ///< robot it is mounted on, "" if none
};

/// Typed publish/subscribe. Values are delivered synchronously, in publication order, by
/// const reference and only for the duration of the call: a subscriber that keeps a value
/// copies it. Subscribing during a publication is not allowed.
class SensorBus {
 public:
  template <typename T>
  using Handler = std::function<void(const SensorStamp&, const T&)>;

  /// Calls `handler` for every value of type T published from now on.
  template <typename T>
  void Subscribe(Handler<T> handler) {
    handlers_[std::type_index(typeid(T))].push_back(
        [h = std::move(handler)](const SensorStamp& s, const void* v) {
          h(s, *static_cast<const T*>(v));
        });
  }

  /// Delivers `value` to the subscribers of T, in the order they subscribed.
  template <typename T>
  void Publish(const SensorStamp& stamp, const T& value) const {
    const auto it = handlers_.find(std::type_index(typeid(T)));
    if (it == handlers_.end()) return;
    for (const auto& h : it->second) h(stamp, &value);
  }

 private:
  std::unordered_map<std::type_index,
                     std::vector<std::function<void(const SensorStamp&, const void*)>>>
      handlers_;
};

/// What a sensor's Update() publishes through: the bus with the stamp of this update.
class SensorOutputs {
 public:
  SensorOutputs(const SensorBus& bus, SensorStamp stamp) : bus_(bus), stamp_(std::move(stamp)) {}

  template <typename T>
  void Publish(const T& value) {
    ++count_;
    bus_.Publish(stamp_, value);
  }
  const SensorStamp& stamp() const { return stamp_; }
  long count() const { return count_; }  ///< values published so far

 private:
  const SensorBus& bus_;
  SensorStamp stamp_;
  long count_ = 0;
};

/// A sensor updated by the loop every period_s seconds of simulation time, first at t = 0.
class Sensor {
 public:
  virtual ~Sensor() = default;
  /// Unique name within a run, e.g. "r1/laser".
  virtual std::string name() const = 0;
  /// Sensor type, e.g. "laser".
  virtual std::string kind() const = 0;
  /// Robot it is mounted on, "" if none.
  virtual std::string robot() const = 0;
  /// Update period in simulation seconds (> 0; rounded to whole time steps by the loop).
  virtual double period_s() const = 0;
  /// Reads the state at simulation time t_s (kinematics and camera poses are up to date)
  /// and publishes zero or more values to `out`.
  virtual void Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) = 0;
};

}  // namespace mjr
