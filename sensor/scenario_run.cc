#include "sensor/scenario_run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "scenes/robot_asset.h"
#include "sensor/camera_sensor.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sensor/victim_sensor.h"
#include "sim/camera.h"
#include "sim/frame_io.h"
#include "sim/mujoco_error.h"
#include "common/random.h"
#include "sim/robot.h"

namespace mjr::sensor {
namespace {

double VerticalFov(const scenes::RobotCameraConfig& c) {
  return VerticalFovFromHorizontal(c.hfov_deg, c.width, c.height);
}

nlohmann::ordered_json RobotJson(const scenes::RobotConfig& r, const std::vector<std::string>& s) {
  return {{"name", r.name},
          {"start", {{"x", r.start.x_m}, {"y", r.start.y_m},
                     {"heading_deg", RoundTo(r.start.yaw_rad * 180.0 / M_PI, 1e-4)}}},
          {"camera", {{"height_m", r.camera.height_m}, {"width", r.camera.width},
                      {"height", r.camera.height}, {"hfov_deg", r.camera.hfov_deg}}},
          {"waypoints", r.path.waypoints.size()},
          {"loop", r.path.loop},
          {"sensors", s}};
}

}  // namespace

void AddRobots(scenes::MjcfDocument& doc, const std::vector<scenes::RobotConfig>& robots) {
  for (const scenes::RobotConfig& r : robots) {
    scenes::RobotAssetOptions o;
    o.camera_height_m = r.camera.height_m;
    o.camera_fovy_deg = VerticalFov(r.camera);
    scenes::Body b = scenes::MakeRobotBody(r.name, o);
    b.Place(Eigen::Vector3d(r.start.x_m, r.start.y_m, 0), r.start.yaw_rad);
    doc.worldbody.children.push_back(std::move(b));
  }
}

ScenarioRun::ScenarioRun(scenes::MjcfDocument doc, RunSetup setup, RunOptions options)
    : setup_(std::move(setup)), options_(options) {
  InstallMujocoErrorHandlers();
  AddRobots(doc, setup_.robots);
  model_ = scenes::LoadDocument(doc, setup_.scenario_file);
  data_ = MakeData(model_.get());

  std::vector<Robot> robots;
  for (const scenes::RobotConfig& r : setup_.robots) {
    robots.emplace_back(model_.get(), r.name, r.path, r.pan_tilt, r.start);
  }
  std::vector<const RobotModel*> models;
  for (const Robot& r : robots) models.push_back(&r.model());
  ConfigureRobotCollisions(model_.get(), models);

  SimLoopOptions lo;
  lo.time_step_s = options_.time_step_s;
  lo.duration_s = setup_.duration_s;
  loop_ = std::make_unique<SimLoop>(model_.get(), data_.get(), std::move(robots), lo);

  // Mount each robot's sensors, with noise streams derived from the run seed.
  for (size_t i = 0; i < setup_.robots.size(); ++i) {
    const scenes::RobotConfig& rc = setup_.robots[i];
    const RobotModel& rm = loop_->robots()[i].model();
    for (const std::string& type : scenes::MountedSensors(rc, setup_.sensors)) {
      if (type == "camera") {
        if (!options_.render) continue;
        CameraOutputOptions out;
        out.save_every = options_.save_every;
        if (options_.save_every > 0 && options_.frames_dir.empty()) {
          throw std::invalid_argument("saving camera frames needs a frames folder");
        }
        out.save_dir = options_.frames_dir / rc.name;
        loop_->AddSensor(std::make_unique<CameraSensor>(
            model_.get(), RobotNames::Camera(rc.name), rc.name, rc.camera,
            setup_.sensors.camera.value_or(scenes::CameraSensorConfig{}), VerticalFov(rc.camera),
            out));
      } else if (type == "laser") {
        loop_->AddSensor(std::make_unique<LaserScanner>(
            model_.get(), rm.laser_site, rm.is_own, rc.name,
            setup_.sensors.laser.value_or(scenes::LaserConfig{}),
            Rng::Derive(setup_.seed, "laser/" + rc.name)));
      } else if (type == "victim_sensor") {
        loop_->AddSensor(std::make_unique<VictimSensor>(
            model_.get(), rm.camera, rm.is_own, rc.name,
            setup_.sensors.victim_sensor.value_or(scenes::VictimSensorConfig{}),
            Rng::Derive(setup_.seed, "victim_sensor/" + rc.name)));
      } else if (type == "odometry") {
        loop_->AddSensor(std::make_unique<Odometry>(
            rm, setup_.sensors.odometry.value_or(scenes::OdometryConfig{}),
            Rng::Derive(setup_.seed, "odometry/" + rc.name)));
      }
    }
  }
}

ScenarioRun::~ScenarioRun() = default;

RunOutcome ScenarioRun::Run(const std::filesystem::path& out_dir, const std::atomic<bool>* stop,
                            const std::function<void(double)>& progress) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw OutputError(out_dir.string() + ": cannot create folder: " + ec.message());
  RunLog log(out_dir / "log.jsonl");

  // Header: everything that defines the run (no wall-clock values).
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const scenes::RobotConfig& r : setup_.robots) {
    const auto mounted = scenes::MountedSensors(r, setup_.sensors);
    robots.push_back(RobotJson(r, mounted));
    for (const std::string& type : mounted) {
      if (type != "victim_sensor") continue;
      robots.back()["victim_sensor_conf"] =
          ToConfMessage(setup_.sensors.victim_sensor.value_or(scenes::VictimSensorConfig{}));
    }
  }
  log.Write({{"type", "header"},
             {"format", "mjrescue-run-log/1"},
             {"scenario", setup_.scenario_file},
             {"world", setup_.world},
             {"seed", setup_.seed},
             {"time_step_s", options_.time_step_s},
             {"duration_s", setup_.duration_s},
             {"render", options_.render},
             {"robots", robots}});

  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome outcome;
  outcome.loop = loop_->Run(&log, stop, progress);
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  outcome.real_time_factor = outcome.wall_s > 0 ? outcome.loop.simulated_s / outcome.wall_s : 0;
  outcome.log_lines = log.lines();

  // Summary (the only output with wall-clock figures).
  nlohmann::ordered_json collisions = nlohmann::ordered_json::array();
  for (const CollisionRecord& c : outcome.loop.collisions) {
    collisions.push_back({{"t", c.t_s}, {"robot", c.robot}, {"other_geom", c.other_geom},
                          {"other_body", c.other_body},
                          {"p_W", {RoundTo(c.p_W.x(), 1e-4), RoundTo(c.p_W.y(), 1e-4),
                                   RoundTo(c.p_W.z(), 1e-4)}}});
  }
  nlohmann::ordered_json rs = nlohmann::ordered_json::array();
  for (const RobotSummary& r : outcome.loop.robots) {
    rs.push_back({{"name", r.name},
                  {"distance_m", RoundTo(r.distance_m, 1e-4)},
                  {"waypoints_reached", r.waypoints_reached},
                  {"stopped_by_collision", r.stopped},
                  {"path_finished", r.path_finished},
                  {"final_pose", {{"x", RoundTo(r.final_pose.x_m, 1e-4)},
                                  {"y", RoundTo(r.final_pose.y_m, 1e-4)},
                                  {"yaw_deg", RoundTo(r.final_pose.yaw_rad * 180 / M_PI, 1e-4)}}}});
  }
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [name, n] : outcome.loop.sensor_updates) {
    const auto it = outcome.loop.sensor_outputs.find(name);
    counts[name] = {{"updates", n}, {"outputs", it == outcome.loop.sensor_outputs.end() ? 0 : it->second}};
  }
  outcome.summary = {{"scenario", setup_.scenario_file},
                     {"world", setup_.world},
                     {"seed", setup_.seed},
                     {"render", options_.render},
                     {"duration_s", setup_.duration_s},
                     {"simulated_s", outcome.loop.simulated_s},
                     {"steps", outcome.loop.steps},
                     {"interrupted", outcome.loop.interrupted},
                     {"wall_s", RoundTo(outcome.wall_s, 1e-3)},
                     {"real_time_factor", RoundTo(outcome.real_time_factor, 1e-3)},
                     {"collisions", collisions},
                     {"robots", rs},
                     {"sensors", counts},
                     {"log_lines", outcome.log_lines}};
  AtomicFileSet files(out_dir);
  files.AddText("summary.json", outcome.summary.dump(2) + "\n");
  files.Commit();
  return outcome;
}

}  // namespace mjr::sensor
