#include "run/object_mapping.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "mapping/localisation.h"
#include "sensor/camera_sensor.h"
#include "sensor/victim_sensor.h"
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

// The VictimSensor's noise is r N(0, 0.05) per axis (sensor/victim_sensor.h): 5 % of the
// range along and across the ray; parts of one victim lie within about a metre.
mapping::TrackerOptions VictimSensorTracking() {
  mapping::TrackerOptions o;
  o.gate_m = 1.0;
  o.range_sigma = 0.05;
  o.bearing_sigma_rad = 0.05;
  o.families = {};
  return o;
}

}  // namespace

ObjectMapping::ObjectMapping(SensorBus& bus, const std::vector<scenes::RobotConfig>& configs,
                             const std::vector<Robot>& robots, bool vision, bool victim_sensor)
    : configs_(configs),
      robots_(robots),
      vision_(vision),
      victim_sensor_(victim_sensor),
      vs_tracker_(VictimSensorTracking()) {
  for (const std::string& cls : mapping::ClassesWithWidths()) widths_[cls] = mapping::ClassWidthM(cls);
  bus.Subscribe<sensor::VictimReport>([this](const SensorStamp& s, const sensor::VictimReport& r) {
    for (const sensor::VictimPart& part : r.parts) {
      const Eigen::Vector3d p = part.X_WS * part.p_S;
      const Eigen::Vector2d c = part.X_WS.translation().head<2>();
      const Eigen::Vector2d d = p.head<2>() - c;
      if (d.norm() < 1e-6) continue;
      mapping::Sighting sg;
      sg.cls = "victim_sensor";
      sg.t_s = part.t_s;
      sg.robot = s.robot;
      sg.camera_W = c;
      sg.bearing_W_rad = std::atan2(d.y(), d.x());
      sg.ground_range_m = d.norm();
      vs_tracker_.Add(sg);
    }
  });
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
    for (const sensor::VisionDetection& d : v.detections) {
      const auto width = widths_.find(d.cls);
      if (width == widths_.end()) continue;  // a class without a physical width
      const double depth = mapping::RangeFromWidth(d.box.width, width->second, cam);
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

std::vector<mapping::TrueObject> ObjectMapping::TrueObjects(const mjModel* m, const mjData* d) {
  std::vector<mapping::TrueObject> out;
  std::map<std::string, std::vector<Eigen::Vector2d>> parts;  // by victim
  std::set<std::string> hands;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    if (!n) continue;
    const std::string name(n);
    if (name.rfind("victim:", 0) != 0) continue;
    const std::string part = PartOf(name);
    const Eigen::Vector2d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    const std::string victim = InstanceOf(name);
    parts[victim].push_back(p);
    if (part == "head" && name == victim + "/head") {
      out.push_back({victim, "face_frontal", p, {}});
    } else if ((part == "hand_left" || part == "hand_right") && hands.insert(victim + "/" + part).second) {
      out.push_back({victim + "/" + part, "hand", p, {}});  // at its first geom
    }
  }
  for (int b = 0; b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    if (!n) continue;
    const std::string name(n);
    for (const char* cls : {"chair", "plant"}) {
      if (name.rfind(std::string(cls) + ":", 0) == 0)
        out.push_back({name, cls, {d->xpos[3 * b], d->xpos[3 * b + 1]}, {}});
    }
  }
  for (mapping::TrueObject& o : out) {
    if (o.family == "face_frontal") o.parts = parts[o.name];
  }
  return out;
}

nlohmann::ordered_json ObjectMapping::Section(const mapping::Tracker& tracker,
                                              const std::vector<mapping::TrueObject>& truth) const {
  const mapping::ScoreResult score = mapping::Score(tracker, truth);
  nlohmann::ordered_json tracks = nlohmann::ordered_json::array();
  for (const mapping::Track& t : tracker.tracks()) {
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
  return {{"objects", objects},
          {"false_tracks", score.false_tracks},
          {"duplicate_tracks", score.duplicate_tracks},
          {"rejected", score.rejected},
          {"tracks", tracks}};
}

nlohmann::ordered_json ObjectMapping::Result(const std::vector<mapping::TrueObject>& truth) const {
  nlohmann::ordered_json out = {{"match_radius_m", mapping::kMatchRadiusM}};
  if (vision_) out["vision"] = Section(tracker_, truth);
  std::vector<mapping::TrueObject> victims;
  for (mapping::TrueObject o : truth) {
    if (o.family != "face_frontal") continue;
    o.family = "victim_sensor";
    victims.push_back(std::move(o));
  }
  if (victim_sensor_) out["victim_sensor"] = Section(vs_tracker_, victims);
  // Per victim, both sensors side by side.
  nlohmann::ordered_json comparison = nlohmann::ordered_json::array();
  auto entry = [](const nlohmann::ordered_json& o) -> nlohmann::ordered_json {
    if (!o.value("found", false)) return {{"found", false}};
    return {{"found", true},
            {"confirmed_t", o["confirmed_t"]},
            {"robot", o["confirmed_robot"]},
            {"range_m", o["confirmed_range_m"]},
            {"error_m", o["error_m"]}};
  };
  for (const mapping::TrueObject& v : victims) {
    nlohmann::ordered_json row = {{"victim", v.name}};
    for (const char* sensor : {"vision", "victim_sensor"}) {
      if (!out.contains(sensor)) continue;
      for (const auto& o : out[sensor]["objects"]) {
        if (o["name"] != v.name) continue;
        row["in_view_frames"] = o["in_view_frames"];  // the same in every section
        row[sensor] = entry(o);
      }
    }
    comparison.push_back(std::move(row));
  }
  out["comparison"] = std::move(comparison);
  return out;
}

namespace {

// Totals of one sensor's section for one family.
nlohmann::ordered_json FamilyTotals(const nlohmann::ordered_json& section, const std::string& family) {
  std::map<int, std::string> family_of;
  for (const auto& t : section["tracks"]) family_of[t["id"].get<int>()] = t["family"];
  int total = 0, in_view = 0, found = 0, found_in_view = 0, false_reports = 0;
  std::vector<double> errors, ranges;
  for (const auto& o : section["objects"]) {
    if (o["family"] != family) continue;
    ++total;
    const bool seen = o["in_view_frames"].get<long>() > 0;
    in_view += seen;
    if (o["found"].get<bool>()) {
      ++found;
      found_in_view += seen;
      errors.push_back(o["error_m"].get<double>());
      ranges.push_back(o["confirmed_range_m"].get<double>());
    }
  }
  for (const auto& id : section["false_tracks"]) false_reports += family_of[id.get<int>()] == family;
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  return {{"total", total},
          {"in_view", in_view},
          {"found", found},
          {"found_in_view", found_in_view},
          {"false_reports", false_reports},
          {"median_range_m", RoundTo(median(ranges), 1e-3)},
          {"median_error_m", RoundTo(median(errors), 1e-3)}};
}

std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace

nlohmann::ordered_json ObjectMapping::Totals(const nlohmann::ordered_json& result) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (result.contains("vision")) {
    nlohmann::ordered_json v = nlohmann::ordered_json::object();
    for (const char* family : {"face_frontal", "hand", "chair", "plant"}) {
      const std::string key =
          std::string(family) == "face_frontal" ? "victims" : std::string(family) + "s";
      v[key] = FamilyTotals(result["vision"], family);
    }
    out["vision"] = std::move(v);
  }
  if (result.contains("victim_sensor"))
    out["victim_sensor"] = {{"victims", FamilyTotals(result["victim_sensor"], "victim_sensor")}};
  return out;
}

std::string ObjectMapping::ComparisonMarkdown(const nlohmann::ordered_json& result) {
  const bool vision = result.contains("vision"), vs = result.contains("victim_sensor");
  std::string md = "# Victims found: vision against the VictimSensor\n\n";
  md += "Per victim, the range of the first confirmed detection (the confirming robot's camera "
        "to the victim's nearest part) and the final position error; the better of the two "
        "starred. A victim is found when a confirmed track lies within " +
        Fixed(result["match_radius_m"].get<double>(), 1) +
        " m of it. \"in view\": camera frames that showed its head at least 20 pixels "
        "high or wide.\n\n";
  md += "| victim | in view | ";
  if (vision) md += "vision range | vision error | ";
  if (vs) md += "VictimSensor range | VictimSensor error | ";
  md += "\n|---|---:|";
  if (vision) md += "---:|---:|";
  if (vs) md += "---:|---:|";
  md += "\n";
  for (const auto& row : result["comparison"]) {
    auto cell = [&](const char* sensor, const char* key, bool higher_better) {
      if (!row.contains(sensor) || !row[sensor]["found"].get<bool>()) return std::string("—");
      const double v = row[sensor][key].get<double>();
      const char* other = std::string(sensor) == "vision" ? "victim_sensor" : "vision";
      bool star = false;
      if (row.contains(other)) {
        star = !row[other]["found"].get<bool>() ||
               (higher_better ? v > row[other][key].get<double>() : v < row[other][key].get<double>());
      }
      return (star ? "★ " : "") + Fixed(v, 1) + " m";
    };
    md += "| " + row["victim"].get<std::string>() + " | " +
          std::to_string(row.value("in_view_frames", 0L)) + " | ";
    if (vision) md += cell("vision", "range_m", true) + " | " + cell("vision", "error_m", false) + " | ";
    if (vs)
      md += cell("victim_sensor", "range_m", true) + " | " + cell("victim_sensor", "error_m", false) +
            " | ";
    md += "\n";
  }
  const nlohmann::ordered_json totals = Totals(result);
  md += "\n| sensor | victims found | of them in view | false reports | median range | median error |\n";
  md += "|---|---:|---:|---:|---:|---:|\n";
  auto total_row = [&](const std::string& label, const nlohmann::ordered_json& t) {
    md += "| " + label + " | " + std::to_string(t["found"].get<int>()) + " of " +
          std::to_string(t["total"].get<int>()) + " | " + std::to_string(t["found_in_view"].get<int>()) +
          " of " + std::to_string(t["in_view"].get<int>()) + " | " +
          std::to_string(t["false_reports"].get<int>()) + " | " +
          Fixed(t["median_range_m"].get<double>(), 1) + " m | " +
          Fixed(t["median_error_m"].get<double>(), 2) + " m |\n";
  };
  if (vision) total_row("vision", totals["vision"]["victims"]);
  if (vs) total_row("VictimSensor", totals["victim_sensor"]["victims"]);
  return md;
}

std::string ObjectMapping::ComparisonCsv(const nlohmann::ordered_json& result) {
  std::vector<std::string> sensors;
  for (const char* sensor : {"vision", "victim_sensor"}) {
    if (result.contains(sensor)) sensors.push_back(sensor);
  }
  std::string csv = "victim,in_view_frames";
  for (const std::string& s : sensors) {
    for (const char* f : {"found", "confirmed_t", "robot", "range_m", "error_m"}) csv += "," + s + "_" + f;
  }
  csv += "\n";
  for (const auto& row : result["comparison"]) {
    csv += row["victim"].get<std::string>() + "," + std::to_string(row.value("in_view_frames", 0L));
    for (const std::string& s : sensors) {
      const auto& e = row[s];
      const bool found = e["found"].get<bool>();
      if (!found) {
        csv += ",false,,,,";
        continue;
      }
      for (const std::string& field :
           {std::string("true"), Fixed(e["confirmed_t"].get<double>(), 3),
            e["robot"].get<std::string>(), Fixed(e["range_m"].get<double>(), 3),
            Fixed(e["error_m"].get<double>(), 3)}) {
        csv += ',';
        csv += field;
      }
    }
    csv += "\n";
  }
  return csv;
}

nlohmann::ordered_json ObjectMapping::ComparisonJson(const nlohmann::ordered_json& result) {
  return {{"match_radius_m", result["match_radius_m"]},
          {"victims", result["comparison"]},
          {"totals", Totals(result)}};
}

}  // namespace mjr::run
