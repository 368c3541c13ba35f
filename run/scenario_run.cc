#include "run/scenario_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/file_io.h"
#include "run/report.h"
#include "scenes/robot_asset.h"
#include "scenes/scenario.h"
#include "sensor/camera_sensor.h"
#include "sim/camera.h"
#include "sim/egl_context.h"
#include "sim/mujoco_error.h"
#include "sim/robot.h"

namespace mjr::run {
namespace {

double VerticalFov(const scenes::RobotCameraConfig& c) {
  return VerticalFovFromHorizontal(c.hfov_deg, c.width, c.height);
}

nlohmann::ordered_json RobotJson(const scenes::RobotConfig& r, const std::vector<std::string>& s) {
  return {{"name", r.name},
          {"start",
           {{"x", r.start.x_m},
            {"y", r.start.y_m},
            {"heading_deg", RoundTo(r.start.yaw_rad * 180.0 / M_PI, 1e-4)}}},
          {"camera",
           {{"height_m", r.camera.height_m},
            {"width", r.camera.width},
            {"height", r.camera.height},
            {"hfov_deg", r.camera.hfov_deg}}},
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
  // In-simulator fog: the model's, before any camera makes its render context.
  if (setup_.sim_fog) SetModelFog(model_.get(), *setup_.sim_fog);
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
  for (const scenes::RobotConfig& rc : setup_.robots) sensor::CheckRobotSensors(rc);
  bool vision = false, victim_sensor = false, laser = false;  // mounted on some robot
  for (size_t i = 0; i < setup_.robots.size(); ++i) {
    const scenes::RobotConfig& rc = setup_.robots[i];
    const RobotModel& rm = loop_->robots()[i].model();
    sensor::MountContext context;
    context.model = model_.get();
    context.robot = &rm;
    context.config = &rc;
    context.seed = setup_.seed;
    context.render = options_.render;
    context.save_every = options_.save_every;
    context.frames_dir = options_.frames_dir;
    context.bus = &loop_->bus();
    context.settings = &setup_.sensors;
    context.corruptions = &setup_.corruptions;
    context.sim_fog = setup_.sim_fog.has_value();
    for (const std::string& type : sensor::MountedSensors(rc, setup_.sensors)) {
      std::unique_ptr<Sensor> s =
          sensor::FindSensorType(type)->mount(context, setup_.sensors.Options(type));
      if (!s) continue;  // not mounted in this run (a camera without rendering)
      vision = vision || s->kind() == "vision";
      victim_sensor = victim_sensor || s->kind() == "victim_sensor";
      laser = laser || s->kind() == "laser";
      loop_->AddSensor(std::move(s));
    }
  }

  // Object mapping: localise, track and score both victim sensors' outputs. The pose and
  // range sources need their sensors on every robot that detects.
  if (vision || victim_sensor) {
    for (const scenes::RobotConfig& rc : setup_.robots) {
      const auto mounted = sensor::MountedSensors(rc, setup_.sensors);
      auto has = [&](const char* type) {
        return std::find(mounted.begin(), mounted.end(), type) != mounted.end();
      };
      auto need = [&](const char* type, const std::string& why) {
        if (!has(type)) {
          throw scenes::ScenarioError(setup_.mapping_where + ": " + why + " needs the " + type +
                                      " sensor on robot '" + rc.name + "'");
        }
      };
      if (setup_.mapping.pose == PoseSource::kOdometry) need("odometry", "mapping.pose: odometry");
      if (has("vision") && setup_.mapping.range == RangeSource::kLaser)
        need("laser", "mapping.range: laser");
      if (has("vision") && setup_.mapping.range == RangeSource::kDepth &&
          !(setup_.sensors.Has("camera") &&
            setup_.sensors.Get<sensor::CameraOptions>("camera").labels)) {
        throw scenes::ScenarioError(setup_.mapping_where +
                                    ": mapping.range: depth needs camera labels (sensors: "
                                    "camera: {labels: true}), which render the depth image");
      }
    }
    mapping_ = std::make_unique<ObjectMapping>(loop_->bus(), model_.get(), data_.get(),
                                               setup_.robots, loop_->robots(), vision,
                                               victim_sensor, setup_.mapping);
  }

  // The occupancy grid and map from the lasers, by the same pose source.
  if (laser) {
    MapRecorderOptions mo;
    mo.grid.cell_m = setup_.mapping.cell_m;
    mo.pose = setup_.mapping.pose;
    mo.image.crop_to_occupied = true;  // what the lasers hit, the paths and the objects
    mo.image.margin_m = 2.0;
    map_ = std::make_unique<MapRecorder>(loop_->bus(), model_.get(), data_.get(), setup_.robots,
                                         loop_->robots(), mo);
  }

  // The run log is the first subscriber: one "sensor" record per published value.
  const sensor::SensorLogSink sink = [this](const SensorStamp& st, nlohmann::ordered_json data,
                                            const std::string& text) {
    if (!log_) return;
    nlohmann::ordered_json rec = {{"type", "sensor"},    {"t", RoundTo(st.t_s, 1e-6)},
                                  {"sensor", st.sensor}, {"kind", st.kind},
                                  {"robot", st.robot},   {"data", std::move(data)}};
    if (!text.empty()) rec["text"] = text;
    log_->Write(rec);
  };
  for (const sensor::SensorType& t : sensor::SensorTypes()) t.subscribe_log(loop_->bus(), sink);
}

ScenarioRun::~ScenarioRun() = default;

RunOutcome ScenarioRun::Run(const std::filesystem::path& out_dir, const std::atomic<bool>* stop,
                            const std::function<void(double)>& progress) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw OutputError(out_dir.string() + ": cannot create folder: " + ec.message());
  RemoveStaleTemporaries(out_dir, /*recursive=*/true);  // what a killed run left
  RunLog log(out_dir / "log.jsonl");

  // Header: everything that defines the run (no wall-clock values).
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const scenes::RobotConfig& r : setup_.robots) {
    const auto mounted = sensor::MountedSensors(r, setup_.sensors);
    robots.push_back(RobotJson(r, mounted));
    for (const std::string& type : mounted) {
      const sensor::SensorType& t = *sensor::FindSensorType(type);
      if (!t.header) continue;
      if (auto entry = t.header(setup_.sensors.Options(type)))
        robots.back()[entry->first] = entry->second;
    }
  }
  nlohmann::ordered_json header = {{"type", "header"},
                                   {"format", "mjrescue-run-log/1"},
                                   {"scenario", setup_.scenario_file},
                                   {"world", setup_.world},
                                   {"seed", setup_.seed},
                                   {"time_step_s", options_.time_step_s},
                                   {"duration_s", setup_.duration_s},
                                   {"render", options_.render},
                                   {"robots", robots}};
  // The camera corruptions, when a scenario has any (logs of the others stay as they were).
  if (!setup_.corruptions.stages().empty()) header["corruptions"] = setup_.corruptions.ToJson();
  // The in-simulator fog, likewise only when there is one.
  if (setup_.sim_fog) {
    header["sim_fog"] = {{"visibility_m", setup_.sim_fog->visibility_m},
                         {"rgb", setup_.sim_fog->rgb}};
  }
  log.Write(header);

  const auto t0 = std::chrono::steady_clock::now();
  auto wall_now = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // Wall clock at every simulated second, for the report's timing plot.
  std::vector<std::pair<double, double>> wall_by_sim = {{0.0, 0.0}};
  const auto sample = [&](double t) {
    if (t >= wall_by_sim.back().first + 1.0) wall_by_sim.emplace_back(t, wall_now());
    if (progress) progress(t);
  };
  RunOutcome outcome;
  log_ = &log;
  try {
    outcome.loop = loop_->Run(&log, stop, sample);
  } catch (...) {
    log_ = nullptr;
    throw;
  }
  log_ = nullptr;
  outcome.wall_s = wall_now();
  if (outcome.loop.simulated_s > wall_by_sim.back().first)
    wall_by_sim.emplace_back(outcome.loop.simulated_s, outcome.wall_s);
  outcome.real_time_factor = outcome.wall_s > 0 ? outcome.loop.simulated_s / outcome.wall_s : 0;
  outcome.log_lines = log.lines();

  // Summary (the only output with wall-clock figures).
  nlohmann::ordered_json collisions = nlohmann::ordered_json::array();
  for (const CollisionRecord& c : outcome.loop.collisions) {
    collisions.push_back(
        {{"t", c.t_s},
         {"robot", c.robot},
         {"other_geom", c.other_geom},
         {"other_body", c.other_body},
         {"p_W", {RoundTo(c.p_W.x(), 1e-4), RoundTo(c.p_W.y(), 1e-4), RoundTo(c.p_W.z(), 1e-4)}}});
  }
  nlohmann::ordered_json rs = nlohmann::ordered_json::array();
  for (const RobotSummary& r : outcome.loop.robots) {
    rs.push_back({{"name", r.name},
                  {"distance_m", RoundTo(r.distance_m, 1e-4)},
                  {"waypoints_reached", r.waypoints_reached},
                  {"stopped_by_collision", r.stopped},
                  {"path_finished", r.path_finished},
                  {"final_pose",
                   {{"x", RoundTo(r.final_pose.x_m, 1e-4)},
                    {"y", RoundTo(r.final_pose.y_m, 1e-4)},
                    {"yaw_deg", RoundTo(r.final_pose.yaw_rad * 180 / M_PI, 1e-4)}}}});
  }
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [name, n] : outcome.loop.sensor_updates) {
    const auto it = outcome.loop.sensor_outputs.find(name);
    const auto wall = outcome.loop.sensor_wall_s.find(name);
    const double wall_s = wall == outcome.loop.sensor_wall_s.end() ? 0 : wall->second;
    counts[name] = {{"updates", n},
                    {"outputs", it == outcome.loop.sensor_outputs.end() ? 0 : it->second},
                    {"wall_s", RoundTo(wall_s, 1e-3)},
                    {"share_of_wall", outcome.wall_s > 0 ? RoundTo(wall_s / outcome.wall_s, 1e-4) : 0.0}};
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
  ReportInputs report;
  // Tracks scored against the objects the scene placed (static: their final positions).
  const std::vector<mapping::TrueObject> truth = ObjectMapping::TrueObjects(model_.get(), data_.get());
  // Scored once: objects.json and the map's markers come from the same result.
  const nlohmann::ordered_json objects = mapping_ ? mapping_->Result(truth) : nlohmann::ordered_json();
  if (map_) {
    const auto true_marks = MapRecorder::TruthOf(truth);
    const auto estimates = mapping_ ? MapRecorder::EstimatesOf(objects, true_marks)
                                    : std::vector<mapping::MapDrawing::Estimate>{};
    report.map_png = map_->MapPng(estimates, true_marks);
    files.AddText("map.png", report.map_png);
  }
  if (mapping_) {
    outcome.summary["objects"] = ObjectMapping::Totals(objects);
    files.AddText("objects.json", objects.dump(1) + "\n");
    files.AddText("comparison.md", ObjectMapping::ComparisonMarkdown(objects));
    files.AddText("comparison.csv", ObjectMapping::ComparisonCsv(objects));
    files.AddText("comparison.json", ObjectMapping::ComparisonJson(objects).dump(1) + "\n");
    std::map<std::string, std::string> crops = mapping_->CropPngs();
    if (!crops.empty()) {
      std::filesystem::create_directories(out_dir / "crops", ec);
      if (ec) throw OutputError((out_dir / "crops").string() + ": cannot create folder: " + ec.message());
    }
    for (const auto& [name, png] : crops) files.AddText("crops/" + name, png);
    report.objects = objects;
    report.crops = std::move(crops);  // staged above; the report embeds them
  }
  // The expectations, on the finished summary (a run interrupted is not judged).
  if (!outcome.loop.interrupted && !setup_.expectations.empty()) {
    outcome.expectations = setup_.expectations.Check(outcome.summary);
    outcome.summary["expectations"] = ExpectationsJson(outcome.expectations);
  }
  report.description = setup_.description;
  report.summary = outcome.summary;
  report.wall_by_sim = std::move(wall_by_sim);
  const ReportFiles pages = MakeReport(report);
  files.AddText("report.html", pages.html);
  files.AddText("report.md", pages.markdown);
  if (!pages.range_png.empty()) files.AddText("report_range.png", pages.range_png);
  files.AddText("report_timing.png", pages.timing_png);
  files.AddText("summary.json", outcome.summary.dump(2) + "\n");
  log.Finish();
  files.Commit();
  return outcome;
}

RunSetup ReadRunSetup(const scenes::Scenario& scenario, const RunRequest& request) {
  RunSetup setup;
  setup.scenario_file = scenario.file;
  setup.world = scenario.world;
  setup.seed = scenario.seed;
  setup.duration_s = request.duration_s.value_or(scenario.duration_s);
  setup.sim_fog = scenario.sim_fog;
  setup.robots = scenes::ParseRobots(scenario.robots, scenario.file);
  for (const scenes::RobotConfig& r : setup.robots) sensor::CheckRobotSensors(r);
  setup.sensors = sensor::ParseSensors(scenario.sensors, scenario.file);
  {
    const YamlReader reader = YamlReader::Throwing<scenes::ScenarioError>(scenario.file);
    setup.mapping = MappingOptions::FromYaml(reader, scenario.mapping);
    setup.corruptions = request.corruptions.empty()
                            ? sensor::CorruptionPipeline::FromYaml(reader, scenario.corruptions)
                            : sensor::CorruptionPipeline::Load(request.corruptions);
    setup.mapping_where = scenario.mapping ? reader.Where(scenario.mapping) : scenario.file;
    setup.expectations = Expectations::FromYaml(reader, scenario.expectations);
    std::set<std::string> mounted;
    for (const scenes::RobotConfig& r : setup.robots) {
      for (const std::string& type : sensor::MountedSensors(r, setup.sensors)) mounted.insert(type);
    }
    setup.expectations.ResolveSensors(reader, mounted);
  }
  setup.description = scenario.description;
  if (request.camera_labels && setup.sensors.Has("camera")) {
    auto camera = setup.sensors.Get<sensor::CameraOptions>("camera");
    camera.labels = *request.camera_labels;
    setup.sensors.Set("camera", camera);
  }
  if (setup.robots.empty()) {
    throw scenes::ScenarioError(scenario.file + ": no robots: the scenario needs a robots: list");
  }
  return setup;
}

namespace {

/// A scenario file read, built and mounted, ready to run: the EGL context (when rendering)
/// and the run that needs it.
struct PreparedRun {
  std::unique_ptr<EglContext> egl;
  std::unique_ptr<ScenarioRun> run;
  double duration_s = 0;
};

PreparedRun PrepareRun(const RunRequest& request) {
  const scenes::Scenario scenario = scenes::LoadScenario(request.scenario);
  RunSetup setup = ReadRunSetup(scenario, request);
  if (!request.scenario_name.empty()) setup.scenario_file = request.scenario_name;
  scenes::BuiltScene scene = scenes::BuildScenario(scenario);
  for (const scenes::RobotConfig& r : setup.robots) {
    if (!scene.floor.IsFree(r.start.x_m, r.start.y_m, 0.3)) {
      throw scenes::ScenarioError(r.where + ": robot '" + r.name +
                                  "' starts on an obstacle (value '" + std::to_string(r.start.x_m) +
                                  ", " + std::to_string(r.start.y_m) + "')");
    }
  }
  RunOptions options;
  options.render = request.render;
  options.time_step_s = request.time_step_s;
  options.save_every = request.save_every;
  options.frames_dir = request.out / "frames";
  PreparedRun p;
  if (options.render) p.egl = EglContext::Create();
  p.duration_s = setup.duration_s;
  p.run = std::make_unique<ScenarioRun>(std::move(scene.doc), std::move(setup), options);
  return p;
}

}  // namespace

void CheckScenarioFile(const RunRequest& request) { (void)PrepareRun(request); }

RunOutcome RunScenarioFile(const RunRequest& request, const std::atomic<bool>* stop,
                           const std::function<void(double, double)>& progress) {
  // Validate everything before touching the output folder.
  PreparedRun p = PrepareRun(request);
  if (!progress) return p.run->Run(request.out, stop);
  const double duration_s = p.duration_s;
  return p.run->Run(request.out, stop, [&](double t) { progress(t, duration_s); });
}

}  // namespace mjr::run
