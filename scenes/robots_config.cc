#include "scenes/robots_config.h"

#include <cmath>
#include <set>
#include <sstream>

#include "scenes/scenario.h"

namespace mjr::scenes {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// "file:line:column" of a node (yaml-cpp marks are 0-based).
std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string Text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

[[noreturn]] void Fail(const std::string& file, const YAML::Node& node, const std::string& msg) {
  throw ScenarioError(Where(file, node) + ": " + msg + " (value '" + Text(node) + "')");
}

// Reads mappings with a fixed set of keys, reporting unknown keys and bad values.
class Reader {
 public:
  Reader(const YAML::Node& node, const std::string& file, const std::string& what,
         std::set<std::string> keys)
      : node_(node), file_(file) {
    if (!node.IsMap()) Fail(file, node, what + " must be a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!keys.count(key)) {
        std::string known;
        for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
        Fail(file, kv.first, "unknown key in " + what + " (known: " + known + ")");
      }
    }
  }
  bool Has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  YAML::Node Get(const std::string& key) const { return node_[key]; }

  double Number(const std::string& key, double fallback, double lo, double hi) const {
    if (!Has(key)) return fallback;
    const YAML::Node n = node_[key];
    double v = 0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !std::isfinite(v)) Fail(file_, n, key + " must be a number");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << key << " must be within [" << lo << ", " << hi << "]";
      Fail(file_, n, os.str());
    }
    return v;
  }
  int Integer(const std::string& key, int fallback, int lo, int hi) const {
    const double v = Number(key, fallback, lo, hi);
    if (v != std::floor(v)) Fail(file_, node_[key], key + " must be an integer");
    return static_cast<int>(v);
  }
  bool Bool(const std::string& key, bool fallback) const {
    if (!Has(key)) return fallback;
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      Fail(file_, node_[key], key + " must be true or false");
    }
  }
  std::string String(const std::string& key, const std::string& fallback) const {
    if (!Has(key)) return fallback;
    if (!node_[key].IsScalar()) Fail(file_, node_[key], key + " must be a string");
    return node_[key].Scalar();
  }

 private:
  YAML::Node node_;
  const std::string& file_;
};

constexpr double kBig = 1e6;

bool ValidName(const std::string& s) {
  if (s.empty() || s.size() > 32) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

PathSpec ParsePath(const YAML::Node& node, const std::string& file) {
  Reader r(node, file, "path", {"loop", "turn_rate_deg_s", "waypoints"});
  PathSpec p;
  p.loop = r.Bool("loop", false);
  p.turn_rate_deg_s = r.Number("turn_rate_deg_s", p.turn_rate_deg_s, 1e-3, 3600);
  const YAML::Node wps = r.Get("waypoints");
  if (!wps.IsDefined() || !wps.IsSequence() || wps.size() == 0) {
    Fail(file, wps.IsDefined() ? wps : node, "path.waypoints must be a non-empty list");
  }
  for (const YAML::Node& w : wps) {
    Reader wr(w, file, "waypoint", {"x", "y", "heading_deg", "speed_mps", "dwell_s"});
    if (!wr.Has("x") || !wr.Has("y")) Fail(file, w, "a waypoint needs x and y");
    Waypoint wp;
    wp.x_m = wr.Number("x", 0, -kBig, kBig);
    wp.y_m = wr.Number("y", 0, -kBig, kBig);
    if (wr.Has("heading_deg")) wp.heading_deg = wr.Number("heading_deg", 0, -3600, 3600);
    wp.speed_mps = wr.Number("speed_mps", wp.speed_mps, 1e-3, 10);
    wp.dwell_s = wr.Number("dwell_s", 0, 0, kBig);
    p.waypoints.push_back(wp);
  }
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    Fail(file, node, e.what());
  }
  return p;
}

PanTiltSchedule ParsePanTilt(const YAML::Node& node, const std::string& file) {
  Reader r(node, file, "pan_tilt", {"keys", "repeat_s"});
  PanTiltSchedule s;
  if (r.Has("repeat_s")) s.repeat_s = r.Number("repeat_s", 1, 1e-3, kBig);
  const YAML::Node keys = r.Get("keys");
  if (keys.IsDefined() && !keys.IsNull()) {
    if (!keys.IsSequence()) Fail(file, keys, "pan_tilt.keys must be a list");
    double last = -1e300;
    for (const YAML::Node& k : keys) {
      Reader kr(k, file, "pan_tilt key", {"t_s", "pan_deg", "tilt_deg"});
      PanTiltKey key;
      key.t_s = kr.Number("t_s", 0, 0, kBig);
      key.pan_deg = kr.Number("pan_deg", 0, -360, 360);
      key.tilt_deg = kr.Number("tilt_deg", 0, -89, 89);
      if (!(key.t_s > last)) Fail(file, k["t_s"].IsDefined() ? k["t_s"] : k,
                                  "pan_tilt key times must increase");
      last = key.t_s;
      s.keys.push_back(key);
    }
  }
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    Fail(file, node, e.what());
  }
  return s;
}

}  // namespace

const std::vector<std::string>& SensorTypes() {
  static const std::vector<std::string> kTypes = {"camera", "laser", "victim_sensor",
                                                  "odometry"};
  return kTypes;
}

std::vector<RobotConfig> ParseRobots(const YAML::Node& robots, const std::string& file) {
  std::vector<RobotConfig> out;
  if (!robots.IsDefined() || robots.IsNull()) return out;  // "robots: []" gives none below
  if (!robots.IsSequence()) Fail(file, robots, "robots must be a list");
  std::set<std::string> names;
  for (const YAML::Node& node : robots) {
    Reader r(node, file, "robot", {"name", "start", "camera", "sensors", "path", "pan_tilt"});
    RobotConfig rc;
    rc.where = Where(file, node);
    if (!r.Has("name")) Fail(file, node, "a robot needs a name");
    rc.name = r.String("name", "");
    if (!ValidName(rc.name)) Fail(file, r.Get("name"), "robot name must match [A-Za-z0-9_]{1,32}");
    if (!names.insert(rc.name).second) Fail(file, r.Get("name"), "duplicate robot name");
    if (!r.Has("start")) Fail(file, node, "a robot needs a start pose");
    {
      Reader s(r.Get("start"), file, "start", {"x", "y", "heading_deg"});
      rc.start.x_m = s.Number("x", 0, -kBig, kBig);
      rc.start.y_m = s.Number("y", 0, -kBig, kBig);
      rc.start.yaw_rad = s.Number("heading_deg", 0, -3600, 3600) * kDegToRad;
    }
    if (r.Has("camera")) {
      Reader c(r.Get("camera"), file, "camera", {"height_m", "width", "height", "hfov_deg"});
      rc.camera.height_m = c.Number("height_m", rc.camera.height_m, 0.3, 2.0);
      rc.camera.width = c.Integer("width", rc.camera.width, 16, 4096);
      rc.camera.height = c.Integer("height", rc.camera.height, 16, 4096);
      rc.camera.hfov_deg = c.Number("hfov_deg", rc.camera.hfov_deg, 1, 170);
    }
    if (r.Has("sensors")) {
      const YAML::Node list = r.Get("sensors");
      if (!list.IsSequence()) Fail(file, list, "robot sensors must be a list of sensor types");
      std::vector<std::string> types;
      for (const YAML::Node& t : list) {
        const std::string type = t.IsScalar() ? t.Scalar() : "";
        bool known = false;
        for (const auto& k : SensorTypes()) known = known || k == type;
        if (!known) Fail(file, t, "unknown sensor type (known: camera, laser, victim_sensor, odometry)");
        types.push_back(type);
      }
      rc.sensors = types;
    }
    if (r.Has("path")) {
      rc.path = ParsePath(r.Get("path"), file);
    }
    if (r.Has("pan_tilt")) rc.pan_tilt = ParsePanTilt(r.Get("pan_tilt"), file);
    out.push_back(std::move(rc));
  }
  return out;
}

SensorsConfig ParseSensors(const YAML::Node& sensors, const std::string& file) {
  SensorsConfig sc;
  if (!sensors.IsDefined() || sensors.IsNull()) return sc;
  if (sensors.IsSequence() && sensors.size() == 0) return sc;  // "sensors: []"
  Reader top(sensors, file, "sensors", {"camera", "laser", "victim_sensor", "odometry"});
  const auto body = [&](const std::string& key) {
    YAML::Node n = top.Get(key);
    return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n;
  };
  if (top.Get("camera").IsDefined()) {
    Reader r(body("camera"), file, "sensors.camera", {"rate_hz", "labels", "shadows"});
    CameraSensorConfig c;
    c.rate_hz = r.Number("rate_hz", c.rate_hz, 1e-3, 1000);
    c.labels = r.Bool("labels", c.labels);
    c.shadows = r.Bool("shadows", c.shadows);
    sc.camera = c;
  }
  if (top.Get("laser").IsDefined()) {
    Reader r(body("laser"), file, "sensors.laser",
             {"rate_hz", "fov_deg", "step_deg", "max_range_m", "noise_sigma_m"});
    LaserConfig c;
    c.rate_hz = r.Number("rate_hz", c.rate_hz, 1e-3, 1000);
    c.fov_deg = r.Number("fov_deg", c.fov_deg, 0, 360);
    c.step_deg = r.Number("step_deg", c.step_deg, 0.01, 360);
    c.max_range_m = r.Number("max_range_m", c.max_range_m, 0.01, 1000);
    c.noise_sigma_m = r.Number("noise_sigma_m", c.noise_sigma_m, 0, 10);
    sc.laser = c;
  }
  if (top.Get("victim_sensor").IsDefined()) {
    Reader r(body("victim_sensor"), file, "sensors.victim_sensor",
             {"name", "range_m", "hfov_deg", "vfov_deg", "step_deg", "phase_period_s", "mean",
              "sigma", "sedan_as_head"});
    VictimSensorConfig c;
    c.name = r.String("name", c.name);
    c.range_m = r.Number("range_m", c.range_m, 0.01, 1000);
    c.hfov_deg = r.Number("hfov_deg", c.hfov_deg, 0, 170);
    c.vfov_deg = r.Number("vfov_deg", c.vfov_deg, 0, 170);
    c.step_deg = r.Number("step_deg", c.step_deg, 0.01, 90);
    c.phase_period_s = r.Number("phase_period_s", c.phase_period_s, 1e-3, 100);
    c.mean = r.Number("mean", c.mean, -1, 1);
    c.sigma = r.Number("sigma", c.sigma, 0, 1);
    c.sedan_as_head = r.Bool("sedan_as_head", c.sedan_as_head);
    sc.victim_sensor = c;
  }
  if (top.Get("odometry").IsDefined()) {
    Reader r(body("odometry"), file, "sensors.odometry",
             {"rate_hz", "trans_sigma_m_per_sqrt_m", "yaw_sigma_deg_per_sqrt_m",
              "yaw_sigma_deg_per_sqrt_deg"});
    OdometryConfig c;
    c.rate_hz = r.Number("rate_hz", c.rate_hz, 1e-3, 1000);
    c.trans_sigma_m_per_sqrt_m = r.Number("trans_sigma_m_per_sqrt_m", c.trans_sigma_m_per_sqrt_m, 0, 10);
    c.yaw_sigma_deg_per_sqrt_m = r.Number("yaw_sigma_deg_per_sqrt_m", c.yaw_sigma_deg_per_sqrt_m, 0, 90);
    c.yaw_sigma_deg_per_sqrt_deg =
        r.Number("yaw_sigma_deg_per_sqrt_deg", c.yaw_sigma_deg_per_sqrt_deg, 0, 90);
    sc.odometry = c;
  }
  return sc;
}

std::vector<std::string> MountedSensors(const RobotConfig& robot, const SensorsConfig& s) {
  std::vector<std::string> out;
  for (const std::string& type : SensorTypes()) {
    bool mounted = (type == "camera" && s.camera) || (type == "laser" && s.laser) ||
                   (type == "victim_sensor" && s.victim_sensor) ||
                   (type == "odometry" && s.odometry);
    // A robot's own list picks sensors (with default settings where not configured).
    if (robot.sensors) {
      mounted = false;
      for (const auto& t : *robot.sensors) mounted = mounted || t == type;
    }
    if (mounted) out.push_back(type);
  }
  return out;
}

}  // namespace mjr::scenes
