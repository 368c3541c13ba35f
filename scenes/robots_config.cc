#include "scenes/robots_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/yaml_reader.h"
#include "scenes/scenario.h"

namespace mjr::scenes {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

constexpr double kBig = 1e6;

bool ValidName(const std::string& s) {
  if (s.empty() || s.size() > 32) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

PathSpec ParsePath(const YamlReader& rd, const YAML::Node& node) {
  const YamlMap r = rd.Map(node, "path", {"loop", "turn_rate_deg_s", "waypoints"});
  PathSpec p;
  p.loop = r.Bool("loop", false);
  p.turn_rate_deg_s = r.Double("turn_rate_deg_s", p.turn_rate_deg_s, 1e-3, 3600);
  const YAML::Node wps = r["waypoints"];
  if (!wps.IsDefined() || !wps.IsSequence() || wps.size() == 0) {
    rd.Fail(wps.IsDefined() ? wps : node, "path.waypoints must be a non-empty list");
  }
  for (const YAML::Node& w : wps) {
    const YamlMap wr = rd.Map(w, "waypoint", {"x", "y", "heading_deg", "speed_mps", "dwell_s"});
    if (!wr.Has("x") || !wr.Has("y")) rd.Fail(w, "a waypoint needs x and y");
    Waypoint wp;
    wp.x_m = wr.Double("x", 0, -kBig, kBig);
    wp.y_m = wr.Double("y", 0, -kBig, kBig);
    if (wr.Has("heading_deg")) wp.heading_deg = wr.Double("heading_deg", 0, -3600, 3600);
    wp.speed_mps = wr.Double("speed_mps", wp.speed_mps, 1e-3, 10);
    wp.dwell_s = wr.Double("dwell_s", 0, 0, kBig);
    p.waypoints.push_back(wp);
  }
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    rd.Fail(node, e.what());
  }
  return p;
}

PanTiltSchedule ParsePanTilt(const YamlReader& rd, const YAML::Node& node) {
  const YamlMap r = rd.Map(node, "pan_tilt", {"keys", "repeat_s"});
  PanTiltSchedule s;
  if (r.Has("repeat_s")) s.repeat_s = r.Double("repeat_s", 1, 1e-3, kBig);
  const YAML::Node keys = r["keys"];
  if (keys.IsDefined() && !keys.IsNull()) {
    if (!keys.IsSequence()) rd.Fail(keys, "pan_tilt.keys must be a list");
    double last = -1e300;
    for (const YAML::Node& k : keys) {
      const YamlMap kr = rd.Map(k, "pan_tilt key", {"t_s", "pan_deg", "tilt_deg"});
      PanTiltKey key;
      key.t_s = kr.Double("t_s", 0, 0, kBig);
      key.pan_deg = kr.Double("pan_deg", 0, -360, 360);
      key.tilt_deg = kr.Double("tilt_deg", 0, -89, 89);
      if (!(key.t_s > last))
        rd.Fail(k["t_s"].IsDefined() ? k["t_s"] : k, "pan_tilt key times must increase");
      last = key.t_s;
      s.keys.push_back(key);
    }
  }
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    rd.Fail(node, e.what());
  }
  return s;
}

}  // namespace

std::vector<RobotConfig> ParseRobots(const YAML::Node& robots, const std::string& file) {
  std::vector<RobotConfig> out;
  const YamlReader rd = YamlReader::Throwing<ScenarioError>(file);
  if (!robots.IsDefined() || robots.IsNull()) return out;  // "robots: []" gives none below
  if (!robots.IsSequence()) rd.Fail(robots, "robots must be a list");
  std::set<std::string> names;
  for (const YAML::Node& node : robots) {
    const YamlMap r =
        rd.Map(node, "robot", {"name", "start", "camera", "sensors", "path", "pan_tilt"});
    RobotConfig rc;
    rc.where = rd.Where(node);
    if (!r.Has("name")) rd.Fail(node, "a robot needs a name");
    rc.name = r.String("name", "");
    if (!ValidName(rc.name)) rd.Fail(r["name"], "robot name must match [A-Za-z0-9_]{1,32}");
    if (!names.insert(rc.name).second) rd.Fail(r["name"], "duplicate robot name");
    if (!r.Has("start")) rd.Fail(node, "a robot needs a start pose");
    {
      const YamlMap s = rd.Map(r["start"], "start", {"x", "y", "heading_deg"});
      rc.start.x_m = s.Double("x", 0, -kBig, kBig);
      rc.start.y_m = s.Double("y", 0, -kBig, kBig);
      rc.start.yaw_rad = s.Double("heading_deg", 0, -3600, 3600) * kDegToRad;
    }
    if (r.Has("camera")) {
      const YamlMap c = rd.Map(r["camera"], "camera", {"height_m", "width", "height", "hfov_deg"});
      rc.camera.height_m = c.Double("height_m", rc.camera.height_m, 0.3, 2.0);
      rc.camera.width = c.Int("width", rc.camera.width, 16, 4096);
      rc.camera.height = c.Int("height", rc.camera.height, 16, 4096);
      rc.camera.hfov_deg = c.Double("hfov_deg", rc.camera.hfov_deg, 1, 170);
    }
    if (r.Has("sensors")) {
      const YAML::Node list = r["sensors"];
      if (!list.IsSequence()) rd.Fail(list, "robot sensors must be a list of sensor types");
      std::vector<std::string> types;
      for (const YAML::Node& t : list) {
        types.push_back(rd.String(t, "robot sensors"));
        rc.sensor_wheres.push_back(rd.Where(t));
      }
      rc.sensors = types;
    }
    if (r.Has("path")) {
      rc.path = ParsePath(rd, r["path"]);
    }
    if (r.Has("pan_tilt")) rc.pan_tilt = ParsePanTilt(rd, r["pan_tilt"]);
    out.push_back(std::move(rc));
  }
  return out;
}

}  // namespace mjr::scenes
