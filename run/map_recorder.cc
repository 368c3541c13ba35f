#include "run/map_recorder.h"

#include <cmath>
#include <stdexcept>

#include "common/png.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"

namespace mjr::run {
namespace {

constexpr double kDeg = M_PI / 180.0;

MapRecorderOptions Validated(MapRecorderOptions options) {
  options.Validate();
  return options;
}

}  // namespace

void MapRecorderOptions::Validate() const {
  grid.Validate();
  image.Validate();
}

MapRecorder::MapRecorder(SensorBus& bus, const mjModel* m, const mjData* d,
                         const std::vector<scenes::RobotConfig>& configs,
                         const std::vector<Robot>& robots, MapRecorderOptions options)
    : data_(d),
      configs_(configs),
      robots_(robots),
      options_(Validated(options)),
      grid_(options_.grid),
      poses_(bus, options_.pose, robots) {
  if (configs.size() != robots.size()) {
    throw std::invalid_argument("MapRecorder: " + std::to_string(configs.size()) +
                                " robot configs for " + std::to_string(robots.size()) +
                                " robots");
  }
  for (size_t i = 0; i < configs.size(); ++i) {
    if (configs[i].name != robots[i].name()) {
      throw std::invalid_argument("MapRecorder: robot " + std::to_string(i) + " is '" +
                                  robots[i].name() + "' but its config names '" +
                                  configs[i].name + "'");
    }
    if (robots[i].model().laser_site >= m->nsite) {
      throw std::invalid_argument("MapRecorder: laser site of robot '" + robots[i].name() +
                                  "' is not a site of the model");
    }
  }
  bus.Subscribe<sensor::LaserScan>(
      [this](const SensorStamp& s, const sensor::LaserScan& scan) { OnScan(s, scan); });
}

PlanarPose MapRecorder::TrueLaserPose(size_t i) const {
  const int site = robots_[i].model().laser_site;
  const mjtNum* p = data_->site_xpos + 3 * site;
  const mjtNum* R = data_->site_xmat + 9 * site;  // row-major; column 0 is the site's x axis
  return {p[0], p[1], std::atan2(R[3], R[0])};
}

void MapRecorder::OnScan(const SensorStamp& stamp, const sensor::LaserScan& scan) {
  size_t i = 0;
  while (i < configs_.size() && configs_[i].name != stamp.robot) ++i;
  if (i == configs_.size() || robots_[i].model().laser_site < 0) {
    ++skipped_;
    return;
  }
  // The laser's pose and the base position: true, or moved by the odometry error at the
  // robot's latest reading (run/pose_source.h, the rule ObjectMapping places detections by).
  PlanarPose laser = TrueLaserPose(i), base = sensor::Odometry::TruePose(robots_[i].model(), data_);
  if (poses_.source() == PoseSource::kOdometry) {
    laser = poses_.Apply(i, laser);
    base = poses_.Apply(i, base);
  }
  grid_.Insert({laser.x_m, laser.y_m}, laser.yaw_rad, scan.angle_min_deg * kDeg,
               scan.angle_step_deg * kDeg, scan.ranges_m, scan.max_range_m);
  std::vector<Eigen::Vector2d>& path = paths_[stamp.robot];
  const Eigen::Vector2d p(base.x_m, base.y_m);
  if (path.empty() || (path.back() - p).norm() > 1e-9) path.push_back(p);
}

mapping::MapDrawing MapRecorder::Drawing(
    const std::vector<mapping::MapDrawing::Estimate>& estimates,
    const std::vector<mapping::MapDrawing::True>& truth) const {
  mapping::MapDrawing drawing;
  drawing.paths = paths_;
  drawing.estimates = estimates;
  drawing.truth = truth;
  return drawing;
}

std::string MapRecorder::MapPng(const std::vector<mapping::MapDrawing::Estimate>& estimates,
                                const std::vector<mapping::MapDrawing::True>& truth) const {
  return EncodePng(mapping::DrawMap(grid_, Drawing(estimates, truth), options_.image));
}

std::vector<mapping::MapDrawing::True> MapRecorder::TruthOf(
    const std::vector<mapping::TrueObject>& truth) {
  std::vector<mapping::MapDrawing::True> out;
  out.reserve(truth.size());
  for (const mapping::TrueObject& t : truth) out.push_back({t.name, t.family, t.p_W});
  return out;
}

std::vector<mapping::MapDrawing::Estimate> MapRecorder::EstimatesOf(
    const nlohmann::ordered_json& result, const std::vector<mapping::MapDrawing::True>& truth) {
  std::map<std::string, int> index_of;
  for (size_t k = 0; k < truth.size(); ++k) index_of.emplace(truth[k].name, static_cast<int>(k));
  std::vector<mapping::MapDrawing::Estimate> out;
  for (const char* sensor : {"vision", "victim_sensor"}) {
    if (!result.contains(sensor)) continue;
    const nlohmann::ordered_json& section = result.at(sensor);
    // Track id -> index of the true object it was matched with.
    std::map<int, int> match;
    const nlohmann::ordered_json& objects = section.at("objects");
    for (size_t k = 0; k < objects.size(); ++k) {
      const auto name = index_of.find(objects[k].at("name").get<std::string>());
      if (objects[k].at("found").get<bool>() && name != index_of.end()) {
        match[objects[k].at("track").get<int>()] = name->second;
      }
    }
    for (const nlohmann::ordered_json& t : section.at("tracks")) {
      mapping::MapDrawing::Estimate e;
      e.sensor = sensor;
      e.family = t.at("family").get<std::string>();
      e.p_W = {t.at("p_W").at(0).get<double>(), t.at("p_W").at(1).get<double>()};
      const auto it = match.find(t.at("id").get<int>());
      e.truth = it == match.end() ? -1 : it->second;
      e.confirmed = t.at("confirmed").get<bool>();
      out.push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace mjr::run
