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

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "scenes/robots_config.h"
#include "sim/labels.h"
#include "common/random.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// One entry of a report: a generic part name and its noisy location.
struct VictimPart {
  std::string name;                                ///< Head, Arm, Hand, Chest, Pelvis, Leg, Foot, ...
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();   ///< location in S, metres (noisy)
};

/// One report (one cycle of four phases).
struct VictimReport {
  double t_s = 0;                ///< simulation time of the cycle's last phase
  std::string sensor_name;       ///< {Name ...}
  std::vector<VictimPart> parts; ///< in the order first hit; empty = {Status NoVictims}
};

/// The USARSim message: "SEN {Time t} {Type VictSensor} {Name n} {PartName p}
/// {Location x,y,z} ..." or "SEN {Time t} {Type VictSensor} {Status NoVictims}".
/// Time with up to 4 decimals, locations with 2.
std::string ToSenMessage(const VictimReport& report);

/// The configuration message: "CONF {Type VictSensor} {Name n} {MaxRange R}
/// {HorizontalFOV rad} {VerticalFOV rad}" (range in metres, FOVs in radians, 4 decimals).
std::string ToConfMessage(const scenes::VictimSensorConfig& config);

/// Structured form of a report for the run log.
nlohmann::ordered_json ToJson(const VictimReport& report);

/// Generic name of a victim part geom (its part name, e.g. "upper_arm_left"): Head, Arm
/// (upper/lower arm, forearm), Hand, Chest (chest, torso), Pelvis, Leg (thigh, calf,
/// shin), Foot; "Unknown" otherwise. Case-insensitive, by prefix.
std::string GenericPartName(const std::string& part);

/// Body side of a part name: "left" for *_l / *_left, "right" for *_r / *_right, else "".
std::string PartSide(const std::string& part);

/// What one phase did with false-alarm volumes (for tests and statistics).
struct FalseAlarmTrial {
  int instance = -1;    ///< LabelIndex instance of the volume
  double distance_m = 0;///< hit distance d
  bool reported = false;
};

/// The sensor. Mounted on a MuJoCo camera (normally a robot's pan-tilt camera), so its
/// fan points where the camera points.
class VictimSensor : public Sensor {
 public:
  /// `camera`: model camera id of the mount. `skip`: per model geom, 1 for geoms the rays
  /// pass through (the robot's own), or empty. `robot` names the robot in outputs.
  VictimSensor(const mjModel* m, int camera, std::vector<char> skip, std::string robot,
               scenes::VictimSensorConfig config, Rng rng);

  std::string name() const override;
  double period_s() const override { return config_.phase_period_s; }
  /// Casts the next phase; after every fourth phase returns the cycle's report (one
  /// output with the SEN text), otherwise nothing.
  std::vector<SensorOutput> Update(const mjModel* m, const mjData* d, double t_s) override;

  /// Casts phase `phase` (0..3) into the current cycle.
  void ScanPhase(const mjModel* m, const mjData* d, int phase);
  /// Ends the cycle: draws the noise, returns the report and clears the cycle.
  VictimReport FinishCycle(double t_s);

  /// (yaw_deg, pitch_deg) of the rays of phase `phase` (0..3): yaw positive to the right,
  /// pitch positive up, phase 1 starting at (+hfov/2, +vfov/2); phases 2-4 shifted by half
  /// a step in yaw, in both, and in pitch (121, 110, 100, 110 rays with the defaults).
  static std::vector<std::pair<double, double>> PhaseAngles(const scenes::VictimSensorConfig& c,
                                                            int phase);
  /// Pose of S in W from the mount camera in d.
  Eigen::Isometry3d SensorPose(const mjData* d) const;

  /// False-alarm decisions of the last ScanPhase().
  const std::vector<FalseAlarmTrial>& last_false_alarms() const { return last_false_alarms_; }
  const scenes::VictimSensorConfig& config() const { return config_; }
  const LabelIndex& index() const { return index_; }

 private:
  struct Hit {
    int instance = -1;
    std::string name, side;
    std::vector<Eigen::Vector3d> p_S;  // exact centres of the distinct geoms hit
    std::vector<int> geoms;
    bool exact = false;                // sedan quirk: no noise
  };
  void AddHit(int instance, const std::string& name, const std::string& side, int geom,
              const Eigen::Vector3d& p_S, bool exact);

  const mjModel* model_;
  int camera_;
  std::vector<char> skip_;
  std::string robot_;
  scenes::VictimSensorConfig config_;
  Rng rng_;
  LabelIndex index_;
  std::vector<int> instance_kind_;        // per instance: 0 other, 1 victim, 2 false alarm, 3 car
  std::vector<std::string> false_alarm_type_;  // per instance
  std::vector<std::string> geom_generic_, geom_side_;  // per geom (victim parts)
  std::vector<Hit> cycle_;
  std::vector<FalseAlarmTrial> last_false_alarms_;
  long phase_count_ = 0;
};

}  // namespace mjr::sensor
