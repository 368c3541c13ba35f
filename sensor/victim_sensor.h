#pragma once
// USARSim's VictimSensor, reproduced as ../shared/reference/victim_sensor.md specifies:
// four interleaved phases of first-hit rays over a 40 x 40 degree fan (one phase per
// 0.2 s, one report per 0.8 s cycle), victim part centres with per-axis noise
// N(mean, sigma) * r, generic part names, no victim ids, and false-alarm volumes.
//
// Model conventions: victims are labelled bodies of class "victim" (sim/labels.h); their
// named geoms are parts, mapped to generic names by GenericPartName(). False-alarm
// volumes are bodies named "false_alarm:<PartName>:<n>" (reported as <PartName>) or
// "false_alarm:<n>" (reported as "FalseAlarm"); every geom in them is the volume. Cars are
// labelled bodies of class "car" or "sedan" (only used by the sedan_as_head quirk).
//
// Sensor frame S (USARSim axes): origin at the camera centre, x forward along the optical
// axis, y right, z down. Locations are reported in S, metres.

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "common/random.h"
#include "sensor/sensor_registry.h"
#include "sim/labels.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// Options of USARSim's VictimSensor (`sensors: victim_sensor:` in a scenario;
/// ../shared/reference/victim_sensor.md):
///   victim_sensor: {range_m: 6, phase_period_s: 0.2, hfov_deg: 40, vfov_deg: 40,
///                   step_deg: 4, mean: 0, sigma: 0.05, sedan_as_head: false}
struct VictimSensorOptions {
  std::string name = "VictimSensor";  ///< the {Name ...} of its messages, non-empty
  double range_m = 6;           ///< ray length = maximum range, metres, [0.01, 1000] (USARSim: 4)
  double hfov_deg = 40;         ///< horizontal extent of the fan, degrees, [0, 170]
  double vfov_deg = 40;         ///< vertical extent, degrees, [0, 170]
  double step_deg = 4;          ///< ray spacing within one phase, degrees, [0.01, 90]
  double phase_period_s = 0.2;  ///< time between phases, [0.001, 100] s; 4 phases make a report
  double mean = 0;              ///< location noise mean, as a fraction of range r, [-1, 1]
  double sigma = 0.05;          ///< location noise std, as a fraction of range r, [0, 1]
  bool sedan_as_head = false;   ///< USARSim quirk: report every car as a Head

  /// Throws OptionError naming the first bad value.
  void Validate() const;
  /// Reads the keys above from `node` (null = defaults) and validates them.
  static VictimSensorOptions FromYaml(const YamlReader& reader, const YAML::Node& node);
};

/// One entry of a report: a generic part name and its noisy location.
struct VictimPart {
  std::string name;  ///< Head, Arm, Hand, Chest, Pelvis, Leg, Foot, ...
  /// Location in S, metres (noisy), in the sensor frame of the phase whose ray first hit
  /// the part (up to three phases, 0.6 s by default, before the report): X_WS below.
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();
  double t_s = 0;  ///< simulation time of that phase
  /// Pose of that phase's sensor frame in W (true pose): p_W = X_WS * p_S.
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
};

/// One report (one cycle of four phases).
struct VictimReport {
  double t_s = 0;                 ///< simulation time of the cycle's last phase
  std::string sensor_name;        ///< {Name ...}
  std::vector<VictimPart> parts;  ///< in the order first hit; empty = {Status NoVictims}
  /// Pose of the sensor frame S in W at the report (true pose: what mapping localises from).
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
};

/// The USARSim message: "SEN {Time t} {Type VictSensor} {Name n} {PartName p}
/// {Location x,y,z} ..." or "SEN {Time t} {Type VictSensor} {Status NoVictims}".
/// Time with up to 4 decimals, locations with 2.
std::string ToSenMessage(const VictimReport& report);

/// The configuration message: "CONF {Type VictSensor} {Name n} {MaxRange R}
/// {HorizontalFOV rad} {VerticalFOV rad}" (range in metres, FOVs in radians, 4 decimals).
std::string ToConfMessage(const VictimSensorOptions& config);

/// Structured form of a report for the run log: {name, status, parts: [{name, p_S, t,
/// X_WS}]} (each part with the time and sensor pose of the phase it was located in).
nlohmann::ordered_json ToJson(const VictimReport& report);
/// {p: [x, y, z] (1e-4 m), q_wxyz: [w, x, y, z] (1e-6)}.
nlohmann::ordered_json PoseJson(const Eigen::Isometry3d& X);

/// Generic name of a victim part geom (its part name, e.g. "upper_arm_left"): Head, Arm
/// (upper/lower arm, forearm), Hand, Chest (chest, torso), Pelvis, Leg (thigh, calf,
/// shin), Foot; "Unknown" otherwise. Case-insensitive, by prefix.
std::string GenericPartName(const std::string& part);

/// Body side of a part name: "left" for *_l / *_left, "right" for *_r / *_right, else "".
std::string PartSide(const std::string& part);

/// What one phase did with false-alarm volumes (for tests and statistics).
struct FalseAlarmTrial {
  int instance = -1;      ///< LabelIndex instance of the volume
  double distance_m = 0;  ///< hit distance d
  bool reported = false;
};

/// The registry entry "victim_sensor": one sensor per robot on its pan-tilt camera; logs
/// ToJson(report) with X_WS, and the SEN line as text. Its CONF line goes in the header.
SensorType VictimSensorType();

/// The sensor. Mounted on a MuJoCo camera (normally a robot's pan-tilt camera), so its
/// fan points where the camera points.
class VictimSensor : public Sensor {
 public:
  /// `camera`: model camera id of the mount. `skip`: per model geom, 1 for geoms the rays
  /// pass through (the robot's own), or empty. `robot` names the robot in outputs.
  VictimSensor(const mjModel* m, int camera, std::vector<char> skip, std::string robot,
               VictimSensorOptions config, Rng rng);

  std::string name() const override;
  std::string kind() const override { return "victim_sensor"; }
  std::string robot() const override { return robot_; }
  double period_s() const override { return config_.phase_period_s; }
  /// Casts the next phase; after every fourth phase publishes the cycle's VictimReport,
  /// otherwise nothing.
  void Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) override;

  /// Casts phase `phase` (0..3), at simulation time t_s, into the current cycle.
  void ScanPhase(const mjModel* m, const mjData* d, int phase, double t_s = 0);
  /// Ends the cycle: draws the noise, returns the report and clears the cycle.
  VictimReport FinishCycle(double t_s);

  /// (yaw_deg, pitch_deg) of the rays of phase `phase` (0..3): yaw positive to the right,
  /// pitch positive up, phase 1 starting at (+hfov/2, +vfov/2); phases 2-4 shifted by half
  /// a step in yaw, in both, and in pitch (121, 110, 100, 110 rays with the defaults).
  static std::vector<std::pair<double, double>> PhaseAngles(const VictimSensorOptions& c,
                                                            int phase);
  /// Pose of S in W from the mount camera in d.
  Eigen::Isometry3d SensorPose(const mjData* d) const;

  /// False-alarm decisions of the last ScanPhase().
  const std::vector<FalseAlarmTrial>& last_false_alarms() const { return last_false_alarms_; }
  const VictimSensorOptions& config() const { return config_; }
  const LabelIndex& index() const { return index_; }

 private:
  struct Hit {
    int instance = -1;
    std::string name, side;
    std::vector<Eigen::Vector3d> p_S;  // exact centres of the distinct geoms hit, in X_WS's S
    std::vector<int> geoms;
    bool exact = false;  // sedan quirk: no noise
    double t_s = 0;      // phase of the first hit, and its sensor pose
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  };
  /// `c_W`: the point in W; it is kept in the frame of the phase that first hit the part.
  void AddHit(int instance, const std::string& name, const std::string& side, int geom,
              const Eigen::Vector3d& c_W, bool exact, const Eigen::Isometry3d& X_WS, double t_s);

  const mjModel* model_;
  int camera_;
  std::vector<char> skip_;
  std::string robot_;
  VictimSensorOptions config_;
  Rng rng_;
  LabelIndex index_;
  std::vector<int> instance_kind_;  // per instance: 0 other, 1 victim, 2 false alarm, 3 car
  std::vector<std::string> false_alarm_type_;          // per instance
  std::vector<std::string> geom_generic_, geom_side_;  // per geom (victim parts)
  std::vector<Hit> cycle_;
  std::vector<FalseAlarmTrial> last_false_alarms_;
  long phase_count_ = 0;
};

}  // namespace mjr::sensor
