#include "sim/sim_loop.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mjr {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kTimeQuantum = 1e-6;  // seconds, for written times
constexpr double kPoseQuantum = 1e-4;  // metres and degrees, for written poses

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

nlohmann::ordered_json ResultRobotJson(const RobotSummary& r) {
  return {{"name", r.name},
          {"distance_m", RoundTo(r.distance_m, kPoseQuantum)},
          {"waypoints_reached", r.waypoints_reached},
          {"stopped_by_collision", r.stopped},
          {"path_finished", r.path_finished}};
}

}  // namespace

void SimLoopOptions::Validate() const {
  if (!(time_step_s > 0) || !std::isfinite(time_step_s)) {
    throw std::invalid_argument("time_step_s (" + std::to_string(time_step_s) + ") must be > 0");
  }
  if (!(duration_s >= 0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument("duration_s (" + std::to_string(duration_s) + ") must be >= 0");
  }
  if (!(pose_period_s >= 0) || !std::isfinite(pose_period_s)) {
    throw std::invalid_argument("pose_period_s (" + std::to_string(pose_period_s) +
                                ") must be >= 0");
  }
}

SimLoop::SimLoop(const mjModel* m, mjData* d, std::vector<Robot> robots, SimLoopOptions options)
    : model_(m), data_(d), robots_(std::move(robots)), options_(options) {
  options_.Validate();
}

void SimLoop::AddSensor(std::unique_ptr<Sensor> sensor) {
  const double period = sensor->period_s();
  if (!(period >= 0.5 * options_.time_step_s) || !std::isfinite(period)) {
    throw std::invalid_argument("sensor '" + sensor->name() + "': period " +
                                std::to_string(period) + " s is shorter than half the time step");
  }
  for (const Scheduled& s : sensors_) {
    if (s.sensor->name() == sensor->name()) {
      throw std::invalid_argument("duplicate sensor name '" + sensor->name() + "'");
    }
  }
  const long steps = std::max(1L, std::lround(period / options_.time_step_s));
  sensors_.push_back({std::move(sensor), steps});
}

void SimLoop::UpdateKinematics() {
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);
  mj_camlight(model_, data_);
}

bool SimLoop::CheckCollisions(double t_s, RunLog* log, LoopResult* result) {
  mj_collision(model_, data_);
  bool any = false;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (!(con.dist < -options_.penetration_tolerance_m)) continue;
    for (Robot& robot : robots_) {
      const bool own1 = robot.model().Owns(con.geom1), own2 = robot.model().Owns(con.geom2);
      if (own1 == own2 || robot.stopped()) continue;
      const int other = own1 ? con.geom2 : con.geom1;
      robot.Block();
      any = true;
      CollisionRecord rec;
      rec.t_s = RoundTo(t_s, kTimeQuantum);
      rec.robot = robot.name();
      rec.other_geom = Name(model_, mjOBJ_GEOM, other);
      const int body = model_->geom_bodyid[other];
      rec.other_body = body == 0 ? "world" : Name(model_, mjOBJ_BODY, body);
      rec.p_W = Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]);
      rec.depth_m = -con.dist;
      if (log) {
        log->Write({{"type", "event"},
                    {"event", "collision"},
                    {"t", rec.t_s},
                    {"robot", rec.robot},
                    {"other_geom", rec.other_geom},
                    {"other_body", rec.other_body},
                    {"p_W",
                     {RoundTo(rec.p_W.x(), kPoseQuantum), RoundTo(rec.p_W.y(), kPoseQuantum),
                      RoundTo(rec.p_W.z(), kPoseQuantum)}},
                    {"depth_m", RoundTo(rec.depth_m, kPoseQuantum)}});
      }
      result->collisions.push_back(std::move(rec));
    }
  }
  return any;
}

void SimLoop::UpdateSensors(long step, double t_s, LoopResult* result) {
  for (Scheduled& s : sensors_) {
    if (step % s.steps_per_update != 0) continue;
    SensorOutputs out(bus_, {t_s, s.sensor->name(), s.sensor->kind(), s.sensor->robot()});
    const auto start = std::chrono::steady_clock::now();
    s.sensor->Update(model_, data_, t_s, out);
    result->sensor_wall_s[out.stamp().sensor] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++result->sensor_updates[out.stamp().sensor];
    if (out.count() > 0) result->sensor_outputs[out.stamp().sensor] += out.count();
  }
}

void SimLoop::WritePoses(double t_s, RunLog* log) const {
  if (!log) return;
  for (const Robot& r : robots_) {
    const RobotState& s = r.state();
    log->Write({{"type", "pose"},
                {"t", RoundTo(t_s, kTimeQuantum)},
                {"robot", r.name()},
                {"x", RoundTo(s.base.x_m, kPoseQuantum)},
                {"y", RoundTo(s.base.y_m, kPoseQuantum)},
                {"yaw_deg", RoundTo(s.base.yaw_rad * kRadToDeg, kPoseQuantum)},
                {"pan_deg", RoundTo(s.pan_deg, kPoseQuantum)},
                {"tilt_deg", RoundTo(s.tilt_deg, kPoseQuantum)},
                {"stopped", r.stopped()}});
  }
}

LoopResult SimLoop::Run(RunLog* log, const std::atomic<bool>* stop,
                        const std::function<void(double)>& progress) {
  LoopResult result;
  const double dt = options_.time_step_s;
  const long total_steps = std::lround(std::ceil(options_.duration_s / dt - 1e-9));
  const long pose_steps = std::max(1L, std::lround(options_.pose_period_s / dt));

  // Initial state: robots where they start; one that starts in contact is stopped at once.
  for (const Robot& r : robots_) r.WriteTo(data_, false);
  UpdateKinematics();
  if (CheckCollisions(0.0, log, &result)) {
    for (const Robot& r : robots_) r.WriteTo(data_, false);
    UpdateKinematics();
  }
  WritePoses(0.0, log);
  UpdateSensors(0, 0.0, &result);

  std::vector<int> reached(robots_.size(), 0);
  long step = 0;
  while (step < total_steps) {
    if (stop && stop->load()) {
      result.interrupted = true;
      break;
    }
    const double t = step * dt;
    // Propose every robot's next state; refuse the motion of those that would collide
    // (repeat, since a refused robot may now be hit by another one).
    for (Robot& r : robots_) r.Propose(t, dt);
    for (const Robot& r : robots_) r.WriteTo(data_, true);
    UpdateKinematics();
    for (size_t pass = 0; pass <= robots_.size(); ++pass) {
      if (!CheckCollisions(t + dt, log, &result)) break;
      for (const Robot& r : robots_) r.WriteTo(data_, !r.stopped());
      UpdateKinematics();
    }
    ++step;
    const double t_next = step * dt;
    for (size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      for (int w : r.Commit()) {
        ++reached[i];
        if (!log) continue;
        const PlanarPose& p = r.state().base;
        log->Write({{"type", "event"},
                    {"event", "waypoint"},
                    {"t", RoundTo(t_next, kTimeQuantum)},
                    {"robot", r.name()},
                    {"index", w},
                    {"x", RoundTo(p.x_m, kPoseQuantum)},
                    {"y", RoundTo(p.y_m, kPoseQuantum)}});
      }
    }
    for (const Robot& r : robots_) r.WriteTo(data_, false);
    UpdateKinematics();
    if (step % pose_steps == 0) WritePoses(t_next, log);
    UpdateSensors(step, t_next, &result);
    if (progress) progress(t_next);
  }

  result.steps = step;
  result.simulated_s = RoundTo(step * dt, kTimeQuantum);
  for (size_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    RobotSummary s;
    s.name = r.name();
    s.waypoints_reached = reached[i];
    s.distance_m = r.follower().distance_m();
    s.stopped = r.stopped();
    s.path_finished = r.follower().finished();
    s.final_pose = r.state().base;
    result.robots.push_back(s);
  }
  if (log) {
    nlohmann::ordered_json robots = nlohmann::ordered_json::array();
    for (const RobotSummary& s : result.robots) robots.push_back(ResultRobotJson(s));
    log->Write({{"type", "end"},
                {"t", result.simulated_s},
                {"steps", result.steps},
                {"interrupted", result.interrupted},
                {"collisions", result.collisions.size()},
                {"robots", robots}});
  }
  return result;
}

}  // namespace mjr
