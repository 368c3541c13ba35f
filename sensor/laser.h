#pragma once
// A SICK-LMS-like laser scanner: a horizontal fan of first-hit rays from a robot's laser
// site, with Gaussian range noise.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "scenes/robots_config.h"
#include "common/random.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// One scan: beam i points at angle_min_deg + i * angle_step_deg in the site's x-y plane
/// (counter-clockwise from the site's +x, i.e. positive = left).
struct LaserScan {
  double angle_min_deg = 0;
  double angle_step_deg = 0;
  double max_range_m = 0;
  std::vector<double> ranges_m;  ///< noisy range per beam, metres; max_range_m = no return
};

/// The scanner. Non-copyable (holds its random stream).
class LaserScanner : public Sensor {
 public:
  /// `site`: model site id of the scanner origin (x forward, z up). `skip`: per model geom,
  /// 1 for geoms the beams pass through (the robot's own), or empty.
  LaserScanner(const mjModel* m, int site, std::vector<char> skip, std::string robot,
               scenes::LaserConfig config, Rng rng);

  std::string name() const override;
  double period_s() const override { return 1.0 / config_.rate_hz; }
  std::vector<SensorOutput> Update(const mjModel* m, const mjData* d, double t_s) override;

  /// Casts one scan from the site's pose in d.
  LaserScan Scan(const mjModel* m, const mjData* d);
  /// Number of beams: floor(fov / step) + 1.
  int beams() const { return beams_; }

 private:
  int site_;
  std::vector<char> skip_;
  std::string robot_;
  scenes::LaserConfig config_;
  Rng rng_;
  int beams_ = 0;
};

}  // namespace mjr::sensor
