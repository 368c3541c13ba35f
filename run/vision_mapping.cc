#include "run/vision_mapping.h"

#include <algorithm>
#include <cmath>

#include "mapping/localisation.h"
#include "sensor/camera_sensor.h"
#include "sensor/vision_sensor.h"
#include "sim/run_log.h"

namespace mjr::run {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kMinViewPx = 20;  // the detectors' smallest window

std::string PartOf(const std::string& name) {
  const size_t slash = name.rfind('/');
  return slash == std::string::npos ? "" : name.substr(slash + 1);
}

std::string InstanceOf(const std::string& name) {
  const size_t slash = name.find('/');
  return slash == std::string::npos ? name : name.substr(0, slash);
}

nlohmann::ordered_json Point(const Eigen::Vector2d& p) {
  return {RoundTo(p.x(), 1e-3), RoundTo(p.y(), 1e-3)};
}

}  // namespace

VisionMapping::VisionMapping(SensorBus& bus, const std::vector<scenes::RobotConfig>& configs,
                             const std::vector<Robot>& robots)
    : configs_(configs), robots_(robots) {
  bus.Subscribe<sensor::VisionDetections>([this](const SensorStamp& s,
                                                 const sensor::VisionDetections& v) {
    size_t i = 0;
    while (i < configs_.size() && configs_[i].name != s.robot) ++i;
    if (i == configs_.size()) return;
    const RobotState& state = robots_[i].state();
    mapping::CameraGeometry cam;
    cam.width_px = v.width;
    cam.height_px = v.height;
    cam.hfov_rad = configs_[i].camera.hfov_deg * kDeg;
    const mapping::CameraPose2d pose =
        mapping::CameraPoseOf(state.base.x_m, state.base.y_m, state.base.yaw_rad,
                              state.pan_deg * kDeg, state.tilt_deg * kDeg);
    const std::vector<std::string> known = mapping::ClassesWithWidths();
    for (const sensor::VisionDetection& d : v.detections) {
      if (std::find(known.begin(), known.end(), d.cls) == known.end()) continue;
      ++detections_;
      const double depth = mapping::RangeFromWidth(d.box.width, mapping::ClassWidthM(d.cls), cam);
      const mapping::Location l =
          mapping::LocateDetection(d.box.x + 0.5 * d.box.width, d.box.y + 0.5 * d.box.height,
                                   depth, mapping::RangeKind::kDepth, cam, pose);
      mapping::Sighting sg;
      sg.cls = d.cls;
      sg.t_s = s.t_s;
      sg.robot = s.robot;
      sg.camera_W = pose.p_W;
      sg.bearing_W_rad = l.bearing_W_rad;
      sg.ground_range_m = l.ground_range_m;
      sg.score = d.score;
      tracker_.Add(sg);
    }
  });
  bus.Subscribe<sensor::CameraFrame>([this](const SensorStamp&, const sensor::CameraFrame& f) {
    if (!f.labels) return;
    for (const ObjectLabel& o : f.labels->objects) {
      std::string key;
      if (o.cls == "victim") {
        if (!o.part) continue;
        if (*o.part == "head") key = o.name;
        else if (*o.part == "hand_left" || *o.part == "hand_right") key = o.name + "/" + *o.part;
      } else if ((o.cls == "chair" || o.cls == "plant") && !o.part) {
        key = o.name;
      }
      // In view when the square box a detector would need around it fits its windows.
      if (key.empty() || std::max(o.bbox_visible.w, o.bbox_visible.h) < kMinViewPx) continue;
      auto [it, fresh] = in_view_.try_emplace(key, 0, o.distance_m);
      ++it->second.first;
      it->second.second = std::min(it->second.second, o.distance_m);
    }
  });
}

std::vector<mapping::TrueObject> VisionMapping::TrueObjects(const mjModel* m, const mjData* d) {
  std::vector<mapping::TrueObject> out;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    if (!n) continue;
    const std::string name(n);
    if (name.rfind("victim:", 0) != 0) continue;
    const std::string part = PartOf(name);
    const Eigen::Vector2d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    if (name == InstanceOf(name) + "/head") {
      out.push_back({InstanceOf(name), "face_frontal", p});
    } else if ((part == "hand_left" || part == "hand_right") &&
               std::none_of(out.begin(), out.end(), [&](const mapping::TrueObject& t) {
                 return t.name == InstanceOf(name) + "/" + part;
               })) {
      out.push_back({InstanceOf(name) + "/" + part, "hand", p});  // the first geom of the hand
    }
  }
  for (int b = 0; b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    if (!n) continue;
    const std::string name(n);
    for (const char* cls : {"chair", "plant"}) {
      if (name.rfind(std::string(cls) + ":", 0) == 0)
        out.push_back({name, cls, {d->xpos[3 * b], d->xpos[3 * b + 1]}});
    }
  }
  return out;
}

nlohmann::ordered_json VisionMapping::Result(const std::vector<mapping::TrueObject>& truth) const {
  const mapping::ScoreResult score = mapping::Score(tracker_, truth);
  nlohmann::ordered_json tracks = nlohmann::ordered_json::array();
  for (const mapping::Track& t : tracker_.tracks()) {
    const mapping::Sighting& best = t.sightings[t.best];
    tracks.push_back({{"id", t.id},
                      {"family", t.family},
                      {"confirmed", t.confirmed},
                      {"p_W", Point(t.p_W)},
                      {"sightings", t.sightings.size()},
                      {"robots", t.robots()},
                      {"first_t", RoundTo(t.sightings.front().t_s, 1e-6)},
                      {"confirmed_t", RoundTo(t.confirmed_t_s, 1e-6)},
                      {"best", {{"t", RoundTo(best.t_s, 1e-6)},
                                {"robot", best.robot},
                                {"class", best.cls},
                                {"score", RoundTo(best.score, 1e-4)}}}});
  }
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (size_t i = 0; i < truth.size(); ++i) {
    const mapping::ObjectScore& o = score.objects[i];
    const auto view = in_view_.find(o.name);
    nlohmann::ordered_json j = {{"name", o.name},
                                {"family", o.family},
                                {"p_W", Point(truth[i].p_W)},
                                {"in_view_frames", view == in_view_.end() ? 0 : view->second.first},
                                {"found", o.found}};
    if (view != in_view_.end()) j["nearest_view_m"] = RoundTo(view->second.second, 1e-3);
    if (o.found) {
      j["track"] = o.track;
      j["confirmed_t"] = RoundTo(o.confirmed_t_s, 1e-6);
      j["confirmed_robot"] = o.confirmed_robot;
      j["confirmed_range_m"] = RoundTo(o.confirmed_range_m, 1e-3);
      j["error_m"] = RoundTo(o.error_m, 1e-3);
    }
    objects.push_back(std::move(j));
  }
  return {{"match_radius_m", 2.0},
          {"objects", objects},
          {"false_tracks", score.false_tracks},
          {"rejected", score.rejected},
          {"tracks", tracks}};
}

nlohmann::ordered_json VisionMapping::Totals(const nlohmann::ordered_json& result) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  std::map<int, std::string> family_of;
  for (const auto& t : result["tracks"]) family_of[t["id"].get<int>()] = t["family"];
  for (const char* family : {"face_frontal", "hand", "chair", "plant"}) {
    int total = 0, in_view = 0, found = 0, found_in_view = 0, false_reports = 0;
    std::vector<double> errors;
    for (const auto& o : result["objects"]) {
      if (o["family"] != family) continue;
      ++total;
      const bool seen = o["in_view_frames"].get<long>() > 0;
      in_view += seen;
      if (o["found"].get<bool>()) {
        ++found;
        found_in_view += seen;
        errors.push_back(o["error_m"].get<double>());
      }
    }
    for (const auto& id : result["false_tracks"]) false_reports += family_of[id.get<int>()] == family;
    std::sort(errors.begin(), errors.end());
    const double median =
        errors.empty() ? 0
                       : (errors.size() % 2 ? errors[errors.size() / 2]
                                            : 0.5 * (errors[errors.size() / 2 - 1] +
                                                     errors[errors.size() / 2]));
    const std::string key = std::string(family) == "face_frontal" ? "victims" : family + std::string("s");
    out[key] = {{"total", total},          {"in_view", in_view},
                {"found", found},          {"found_in_view", found_in_view},
                {"false_reports", false_reports},
                {"median_error_m", RoundTo(median, 1e-3)}};
  }
  return out;
}

}  // namespace mjr::run
