#include "sensor/laser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/ray_cast.h"

namespace mjr::sensor {

LaserScanner::LaserScanner(const mjModel* m, int site, std::vector<char> skip,
                           std::string robot, scenes::LaserConfig config, Rng rng)
    : site_(site), skip_(std::move(skip)), robot_(std::move(robot)), config_(config), rng_(rng) {
  if (site < 0 || site >= m->nsite) {
    throw std::invalid_argument("laser: site id " + std::to_string(site) +
                                " is not a site of the model");
  }
  if (!(config_.rate_hz > 0) || !(config_.step_deg > 0) || !(config_.fov_deg >= 0) ||
      !(config_.max_range_m > 0) || !(config_.noise_sigma_m >= 0)) {
    throw std::invalid_argument("laser: rate, step and range must be > 0, fov and noise >= 0");
  }
  beams_ = static_cast<int>(std::floor(config_.fov_deg / config_.step_deg + 1e-9)) + 1;
}

std::string LaserScanner::name() const { return robot_.empty() ? "laser" : robot_ + "/laser"; }

LaserScan LaserScanner::Scan(const mjModel* m, const mjData* d) {
  LaserScan scan;
  scan.angle_min_deg = -0.5 * (beams_ - 1) * config_.step_deg;
  scan.angle_step_deg = config_.step_deg;
  scan.max_range_m = config_.max_range_m;
  const mjtNum* p = d->site_xpos + 3 * site_;
  const mjtNum* R = d->site_xmat + 9 * site_;  // row-major; columns are the site's axes
  scan.ranges_m.reserve(beams_);
  for (int i = 0; i < beams_; ++i) {
    const double a = (scan.angle_min_deg + i * config_.step_deg) * M_PI / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    // Beam direction: cos(a) x_site + sin(a) y_site.
    const double dir[3] = {c * R[0] + s * R[1], c * R[3] + s * R[4], c * R[6] + s * R[7]};
    const RayHit hit = CastRay(m, d, p, dir, config_.max_range_m, skip_);
    double r = config_.max_range_m;
    if (hit.geom >= 0) {
      r = hit.distance_m;
      if (config_.noise_sigma_m > 0) r += rng_.Normal(0.0, config_.noise_sigma_m);
      r = std::clamp(r, 0.0, config_.max_range_m);
    }
    scan.ranges_m.push_back(r);
  }
  return scan;
}

std::vector<SensorOutput> LaserScanner::Update(const mjModel* m, const mjData* d, double t_s) {
  const LaserScan scan = Scan(m, d);
  std::vector<long> mm;
  mm.reserve(scan.ranges_m.size());
  for (double r : scan.ranges_m) mm.push_back(std::lround(r * 1000.0));
  SensorOutput out;
  out.kind = "laser";
  out.robot = robot_;
  out.data = {{"angle_min_deg", scan.angle_min_deg},
              {"angle_step_deg", scan.angle_step_deg},
              {"max_range_m", scan.max_range_m},
              {"ranges_mm", mm}};
  return {out};
}

}  // namespace mjr::sensor
