#pragma once
// A SICK-LMS-like laser scanner: a horizontal fan of first-hit rays from a robot's laser
// site, with Gaussian range noise.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "common/random.h"
#include "sensor/sensor_registry.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// Options of the laser (`sensors: laser:` in a scenario):
///   laser: {rate_hz: 10, fov_deg: 180, step_deg: 1, max_range_m: 20, noise_sigma_m: 0.01}
struct LaserOptions {
  double rate_hz = 10;          ///< scans per simulated second, in [0.001, 1000]
  double fov_deg = 180;         ///< angular extent, centred on the robot's heading, [0, 360]
  double step_deg = 1;          ///< angle between beams, degrees, in [0.01, 360]
  double max_range_m = 20;      ///< maximum range, metres, in [0.01, 1000]; no hit reads this
  double noise_sigma_m = 0.01;  ///< Gaussian range noise (std), metres, in [0, 10]

  /// Throws OptionError naming the first bad value.
  void Validate() const;
  /// Reads the keys above from `node` (null = defaults) and validates them. Throws the
  /// reader's error at the bad value.
  static LaserOptions FromYaml(const YamlReader& reader, const YAML::Node& node);
};

/// One scan: beam i points at angle_min_deg + i * angle_step_deg in the site's x-y plane
/// (counter-clockwise from the site's +x, i.e. positive = left).
struct LaserScan {
  double angle_min_deg = 0;
  double angle_step_deg = 0;
  double max_range_m = 0;
  std::vector<double> ranges_m;  ///< noisy range per beam, metres; max_range_m = no return
};

/// The registry entry "laser": one scanner per robot on its laser site; logs
/// {angle_min_deg, angle_step_deg, max_range_m, ranges_mm}.
SensorType LaserSensorType();

/// The scanner. Non-copyable (holds its random stream).
class LaserScanner : public Sensor {
 public:
  /// `site`: model site id of the scanner origin (x forward, z up). `skip`: per model geom,
  /// 1 for geoms the beams pass through (the robot's own), or empty; the geoms of
  /// false-alarm volumes (bodies "false_alarm:...") are always passed through.
  LaserScanner(const mjModel* m, int site, std::vector<char> skip, std::string robot,
               LaserOptions options, Rng rng);

  std::string name() const override;
  std::string kind() const override { return "laser"; }
  std::string robot() const override { return robot_; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  /// Publishes one LaserScan.
  void Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) override;

  /// Casts one scan from the site's pose in d.
  LaserScan Scan(const mjModel* m, const mjData* d);
  /// Number of beams: floor(fov / step) + 1.
  int beams() const { return beams_; }

 private:
  int site_;
  std::vector<char> skip_;
  std::string robot_;
  LaserOptions config_;
  Rng rng_;
  int beams_ = 0;
};

}  // namespace mjr::sensor
