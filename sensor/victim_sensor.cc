#include "sensor/victim_sensor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/yaml_reader.h"
#include "sim/ray_cast.h"
#include "sim/run_log.h"

namespace mjr::sensor {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
enum Kind { kOther = 0, kVictim = 1, kFalseAlarm = 2, kCar = 3 };

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool StartsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
bool EndsWith(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

// Number with at most `decimals` decimals, trailing zeros removed.
std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string Location(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return std::string(buf) == "-0.00" ? "0.00" : buf;
}

}  // namespace

std::string GenericPartName(const std::string& part) {
  const std::string p = Lower(part);
  if (StartsWith(p, "head")) return "Head";
  if (StartsWith(p, "hand")) return "Hand";
  if (StartsWith(p, "upper_arm") || StartsWith(p, "lower_arm") || StartsWith(p, "forearm") ||
      StartsWith(p, "arm")) {
    return "Arm";
  }
  if (StartsWith(p, "chest") || StartsWith(p, "torso")) return "Chest";
  if (StartsWith(p, "pelvis")) return "Pelvis";
  if (StartsWith(p, "thigh") || StartsWith(p, "calf") || StartsWith(p, "shin") ||
      StartsWith(p, "leg")) {
    return "Leg";
  }
  if (StartsWith(p, "foot")) return "Foot";
  return "Unknown";
}

std::string PartSide(const std::string& part) {
  const std::string p = Lower(part);
  if (EndsWith(p, "_left") || EndsWith(p, "_l")) return "left";
  if (EndsWith(p, "_right") || EndsWith(p, "_r")) return "right";
  return "";
}

std::string ToSenMessage(const VictimReport& r) {
  std::string s = "SEN {Time " + Fixed(r.t_s, 4) + "} {Type VictSensor}";
  if (r.parts.empty()) return s + " {Status NoVictims}";
  s += " {Name " + r.sensor_name + "}";
  for (const VictimPart& p : r.parts) {
    s += " {PartName " + p.name + "} {Location " + Location(p.p_S.x()) + "," + Location(p.p_S.y()) +
         "," + Location(p.p_S.z()) + "}";
  }
  return s;
}

void VictimSensorOptions::Validate() const {
  if (name.empty()) throw OptionError("name", "", "must not be empty");
  RequireWithin("range_m", range_m, 0.01, 1000);
  RequireWithin("hfov_deg", hfov_deg, 0, 170);
  RequireWithin("vfov_deg", vfov_deg, 0, 170);
  RequireWithin("step_deg", step_deg, 0.01, 90);
  RequireWithin("phase_period_s", phase_period_s, 1e-3, 100);
  RequireWithin("mean", mean, -1, 1);
  RequireWithin("sigma", sigma, 0, 1);
}

VictimSensorOptions VictimSensorOptions::FromYaml(const YamlReader& reader,
                                                  const YAML::Node& node) {
  const YamlMap m = reader.Map(node, "sensors.victim_sensor",
                               {"name", "range_m", "hfov_deg", "vfov_deg", "step_deg",
                                "phase_period_s", "mean", "sigma", "sedan_as_head"});
  VictimSensorOptions o;
  o.name = m.String("name", o.name);
  o.range_m = m.Double("range_m", o.range_m);
  o.hfov_deg = m.Double("hfov_deg", o.hfov_deg);
  o.vfov_deg = m.Double("vfov_deg", o.vfov_deg);
  o.step_deg = m.Double("step_deg", o.step_deg);
  o.phase_period_s = m.Double("phase_period_s", o.phase_period_s);
  o.mean = m.Double("mean", o.mean);
  o.sigma = m.Double("sigma", o.sigma);
  o.sedan_as_head = m.Bool("sedan_as_head", o.sedan_as_head);
  m.Validate([&] { o.Validate(); });
  return o;
}

SensorType VictimSensorType() {
  SensorType t = SensorTypeFor<VictimSensorOptions>(
      "victim_sensor", [](const MountContext& c, const VictimSensorOptions& o) {
        return std::make_unique<VictimSensor>(
            c.model, c.robot->camera, c.robot->is_own, c.config->name, o,
            Rng::Derive(c.seed, "victim_sensor/" + c.config->name));
      });
  t.subscribe_log = [](SensorBus& bus, const SensorLogSink& sink) {
    bus.Subscribe<VictimReport>([sink](const SensorStamp& s, const VictimReport& report) {
      nlohmann::ordered_json j = ToJson(report);
      j["X_WS"] = PoseJson(report.X_WS);
      sink(s, std::move(j), ToSenMessage(report));
    });
  };
  t.header =
      [](const SensorOptions& o) -> std::optional<std::pair<std::string, nlohmann::ordered_json>> {
    return std::make_pair(
        std::string("victim_sensor_conf"),
        nlohmann::ordered_json(ToConfMessage(std::any_cast<VictimSensorOptions>(o))));
  };
  return t;
}

std::string ToConfMessage(const VictimSensorOptions& c) {
  return "CONF {Type VictSensor} {Name " + c.name + "} {MaxRange " + Fixed(c.range_m, 4) +
         "} {HorizontalFOV " + Fixed(c.hfov_deg * kDegToRad, 4) + "} {VerticalFOV " +
         Fixed(c.vfov_deg * kDegToRad, 4) + "}";
}

nlohmann::ordered_json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"p",
           {RoundTo(X.translation().x(), 1e-4), RoundTo(X.translation().y(), 1e-4),
            RoundTo(X.translation().z(), 1e-4)}},
          {"q_wxyz",
           {RoundTo(q.w(), 1e-6), RoundTo(q.x(), 1e-6), RoundTo(q.y(), 1e-6), RoundTo(q.z(), 1e-6)}}};
}

nlohmann::ordered_json ToJson(const VictimReport& r) {
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (const VictimPart& p : r.parts) {
    parts.push_back(
        {{"name", p.name},
         {"p_S", {RoundTo(p.p_S.x(), 1e-4), RoundTo(p.p_S.y(), 1e-4), RoundTo(p.p_S.z(), 1e-4)}},
         {"t", RoundTo(p.t_s, 1e-6)},
         {"X_WS", PoseJson(p.X_WS)}});
  }
  return {{"name", r.sensor_name},
          {"status", r.parts.empty() ? "NoVictims" : "Victims"},
          {"parts", parts}};
}

VictimSensor::VictimSensor(const mjModel* m, int camera, std::vector<char> skip, std::string robot,
                           VictimSensorOptions config, Rng rng)
    : model_(m),
      camera_(camera),
      skip_(std::move(skip)),
      robot_(std::move(robot)),
      config_(std::move(config)),
      rng_(rng),
      index_(LabelIndex::Build(m, false)) {
  if (camera < 0 || camera >= m->ncam) {
    throw std::invalid_argument("victim sensor: camera id " + std::to_string(camera) +
                                " is not a camera of the model");
  }
  try {
    config_.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument("victim sensor '" + config_.name + "': " + e.what());
  }
  // Classify instances, and name the victim parts once.
  const auto& inst = index_.instances();
  instance_kind_.assign(inst.size(), kOther);
  false_alarm_type_.assign(inst.size(), "");
  for (size_t i = 0; i < inst.size(); ++i) {
    const std::string cls = Lower(inst[i].cls);
    if (cls == "victim") instance_kind_[i] = kVictim;
    if (cls == "car" || cls == "sedan") instance_kind_[i] = kCar;
    if (cls == "false_alarm") {
      instance_kind_[i] = kFalseAlarm;
      const size_t colon = inst[i].id.find(':');
      false_alarm_type_[i] =
          colon == std::string::npos ? "FalseAlarm" : inst[i].id.substr(0, colon);
      if (false_alarm_type_[i].empty()) false_alarm_type_[i] = "FalseAlarm";
    }
  }
  geom_generic_.assign(m->ngeom, "Unknown");
  geom_side_.assign(m->ngeom, "");
  for (int g = 0; g < m->ngeom; ++g) {
    const int part = index_.geom_part(g);
    if (part < 0) continue;
    geom_generic_[g] = GenericPartName(index_.parts()[part].name);
    geom_side_[g] = PartSide(index_.parts()[part].name);
  }
}

std::string VictimSensor::name() const {
  return robot_.empty() ? "victim_sensor" : robot_ + "/victim_sensor";
}

std::vector<std::pair<double, double>> VictimSensor::PhaseAngles(const VictimSensorOptions& c,
                                                                 int phase) {
  const bool yaw_shift = phase == 1 || phase == 2;
  const bool pitch_shift = phase == 2 || phase == 3;
  const double h = c.step_deg;
  const double yaw0 = c.hfov_deg / 2 - (yaw_shift ? h / 2 : 0);
  const double pitch0 = c.vfov_deg / 2 - (pitch_shift ? h / 2 : 0);
  // Counts by integer arithmetic, so 40 / 4 gives exactly 11 rays, not 10.
  const int n_yaw = static_cast<int>(std::floor((2 * yaw0) / h + 1e-9)) + 1;
  const int n_pitch = static_cast<int>(std::floor((2 * pitch0) / h + 1e-9)) + 1;
  std::vector<std::pair<double, double>> out;
  if (yaw0 < 0 || pitch0 < 0) return out;
  for (int i = 0; i < n_pitch; ++i) {
    for (int j = 0; j < n_yaw; ++j) out.emplace_back(yaw0 - j * h, pitch0 - i * h);
  }
  return out;
}

Eigen::Isometry3d VictimSensor::SensorPose(const mjData* d) const {
  // MuJoCo camera axes (x right, y up, looking along -z) -> S (x forward, y right, z down).
  const mjtNum* x = d->cam_xmat + 9 * camera_;
  Eigen::Matrix3d R_WCam;
  R_WCam << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear().col(0) = -R_WCam.col(2);
  X_WS.linear().col(1) = R_WCam.col(0);
  X_WS.linear().col(2) = -R_WCam.col(1);
  const mjtNum* p = d->cam_xpos + 3 * camera_;
  X_WS.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X_WS;
}

void VictimSensor::AddHit(int instance, const std::string& name, const std::string& side, int geom,
                          const Eigen::Vector3d& c_W, bool exact, const Eigen::Isometry3d& X_WS,
                          double t_s) {
  for (Hit& h : cycle_) {
    if (h.instance == instance && h.name == name && h.side == side) {
      if (std::find(h.geoms.begin(), h.geoms.end(), geom) == h.geoms.end()) {
        h.geoms.push_back(geom);
        h.p_S.push_back(h.X_WS.inverse() * c_W);  // in the frame of the part's first hit
      }
      return;
    }
  }
  cycle_.push_back({instance, name, side, {X_WS.inverse() * c_W}, {geom}, exact, t_s, X_WS});
}

void VictimSensor::ScanPhase(const mjModel* m, const mjData* d, int phase, double t_s) {
  const Eigen::Isometry3d X_WS = SensorPose(d);
  last_false_alarms_.clear();
  std::vector<char> decided(index_.instances().size(), 0);  // false alarms, this phase
  for (const auto& [yaw_deg, pitch_deg] : PhaseAngles(config_, phase)) {
    const double yaw = yaw_deg * kDegToRad, pitch = pitch_deg * kDegToRad;
    const Eigen::Vector3d dir_S(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                -std::sin(pitch));
    const Eigen::Vector3d dir_W = X_WS.linear() * dir_S;
    const Eigen::Vector3d p_W = X_WS.translation();
    const RayHit hit = CastRay(m, d, p_W.data(), dir_W.data(), config_.range_m, skip_);
    if (hit.geom < 0) continue;
    const int inst = index_.geom_instance(hit.geom);
    if (inst < 0) continue;
    const mjtNum* c = d->geom_xpos + 3 * hit.geom;
    const Eigen::Vector3d centre_W(c[0], c[1], c[2]);
    if (instance_kind_[inst] == kVictim) {
      AddHit(inst, geom_generic_[hit.geom], geom_side_[hit.geom], hit.geom, centre_W, false, X_WS,
             t_s);
    } else if (instance_kind_[inst] == kFalseAlarm && !decided[inst]) {
      // Suppressed when |d t| <= sigma R / 3 with t ~ N(0, sigma); ignored for the rest of
      // the phase either way.
      decided[inst] = 1;
      const double t = rng_.Normal(0.0, config_.sigma);
      const bool reported = std::abs(hit.distance_m * t) > config_.sigma * config_.range_m / 3.0;
      last_false_alarms_.push_back({inst, hit.distance_m, reported});
      if (reported) {
        const int body = index_.instances()[inst].body_id;
        const mjtNum* b = d->xpos + 3 * body;
        AddHit(inst, false_alarm_type_[inst], "", -1, Eigen::Vector3d(b[0], b[1], b[2]), false,
               X_WS, t_s);
      }
    }
  }
  // The quirk: every car reported as a Head at its exact location.
  if (config_.sedan_as_head) {
    for (size_t i = 0; i < instance_kind_.size(); ++i) {
      if (instance_kind_[i] != kCar) continue;
      const mjtNum* b = d->xpos + 3 * index_.instances()[i].body_id;
      AddHit(static_cast<int>(i), "Head", "", -1, Eigen::Vector3d(b[0], b[1], b[2]), true, X_WS,
             t_s);
    }
  }
}

VictimReport VictimSensor::FinishCycle(double t_s) {
  VictimReport report;
  report.t_s = t_s;
  report.sensor_name = config_.name;
  for (const Hit& h : cycle_) {
    // Noise per geom, x' = x + r N(mean, sigma) per axis; the halves of a limb averaged.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : h.p_S) {
      Eigen::Vector3d q = p;
      if (!h.exact) {
        const double r = p.norm();
        for (int k = 0; k < 3; ++k) q[k] += r * rng_.Normal(config_.mean, config_.sigma);
      }
      sum += q;
    }
    report.parts.push_back({h.name, sum / static_cast<double>(h.p_S.size()), h.t_s, h.X_WS});
  }
  cycle_.clear();
  return report;
}

void VictimSensor::Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) {
  const int phase = static_cast<int>(phase_count_ % 4);
  ++phase_count_;
  ScanPhase(m, d, phase, t_s);
  if (phase != 3) return;
  VictimReport report = FinishCycle(t_s);
  report.X_WS = SensorPose(d);
  out.Publish(report);
}

}  // namespace mjr::sensor
