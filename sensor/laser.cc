#include "sensor/laser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/yaml_reader.h"
#include "sim/ray_cast.h"

namespace mjr::sensor {

void LaserOptions::Validate() const {
  RequireWithin("rate_hz", rate_hz, 1e-3, 1000);
  RequireWithin("fov_deg", fov_deg, 0, 360);
  RequireWithin("step_deg", step_deg, 0.01, 360);
  RequireWithin("max_range_m", max_range_m, 0.01, 1000);
  RequireWithin("noise_sigma_m", noise_sigma_m, 0, 10);
}

LaserOptions LaserOptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  const YamlMap m = reader.Map(node, "sensors.laser",
                               {"rate_hz", "fov_deg", "step_deg", "max_range_m", "noise_sigma_m"});
  LaserOptions o;
  o.rate_hz = m.Double("rate_hz", o.rate_hz);
  o.fov_deg = m.Double("fov_deg", o.fov_deg);
  o.step_deg = m.Double("step_deg", o.step_deg);
  o.max_range_m = m.Double("max_range_m", o.max_range_m);
  o.noise_sigma_m = m.Double("noise_sigma_m", o.noise_sigma_m);
  m.Validate([&] { o.Validate(); });
  return o;
}

SensorType LaserSensorType() {
  SensorType t =
      SensorTypeFor<LaserOptions>("laser", [](const MountContext& c, const LaserOptions& o) {
        return std::make_unique<LaserScanner>(c.model, c.robot->laser_site, c.robot->is_own,
                                              c.config->name, o,
                                              Rng::Derive(c.seed, "laser/" + c.config->name));
      });
  t.subscribe_log = [](SensorBus& bus, const SensorLogSink& sink) {
    bus.Subscribe<LaserScan>([sink](const SensorStamp& s, const LaserScan& scan) {
      std::vector<long> mm;
      mm.reserve(scan.ranges_m.size());
      for (double r : scan.ranges_m) mm.push_back(std::lround(r * 1000.0));
      sink(s,
           {{"angle_min_deg", scan.angle_min_deg},
            {"angle_step_deg", scan.angle_step_deg},
            {"max_range_m", scan.max_range_m},
            {"ranges_mm", mm}},
           "");
    });
  };
  return t;
}

LaserScanner::LaserScanner(const mjModel* m, int site, std::vector<char> skip, std::string robot,
                           LaserOptions options, Rng rng)
    : site_(site), skip_(std::move(skip)), robot_(std::move(robot)), config_(options), rng_(rng) {
  if (site < 0 || site >= m->nsite) {
    throw std::invalid_argument("laser: site id " + std::to_string(site) +
                                " is not a site of the model");
  }
  try {
    config_.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument("laser '" + name() + "': " + e.what());
  }
  beams_ = static_cast<int>(std::floor(config_.fov_deg / config_.step_deg + 1e-9)) + 1;
  // USARSim's false-alarm volumes ("false_alarm:..." bodies) exist for the VictimSensor
  // only: the beams pass through them.
  for (int g = 0; g < m->ngeom; ++g) {
    const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    if (!body || std::string(body).rfind("false_alarm:", 0) != 0) continue;
    if (skip_.empty()) skip_.assign(static_cast<size_t>(m->ngeom), 0);
    skip_[static_cast<size_t>(g)] = 1;
  }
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

void LaserScanner::Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) {
  out.Publish(Scan(m, d));
}

}  // namespace mjr::sensor
