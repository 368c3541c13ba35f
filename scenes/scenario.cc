#include "scenes/scenario.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/file_io.h"
#include "scenes/asset_factory.h"
#include "scenes/false_alarm.h"
#include "scenes/worlds_internal.h"

namespace mjr::scenes {
namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// One entry of `objects:`.
FixedObject ParseObject(const YamlReader& r, const YAML::Node& n,
                        const std::vector<std::string>& kinds) {
  r.CheckMap(n, {"kind", "variant", "id", "pose", "head_yaw_deg", "head_pitch_deg", "params"},
             {"kind", "id", "pose"}, "object");
  FixedObject f;
  f.where = WhereFromMark(r.file(), n.Mark());
  f.kind = r.String(n["kind"]);
  if (std::find(kinds.begin(), kinds.end(), f.kind) == kinds.end()) {
    r.Fail(n["kind"], "unknown object kind (known: " + Join(kinds) + ")");
  }
  if (n["variant"]) {
    f.variant = r.String(n["variant"]);
    const auto variants = f.kind == "false_alarm" ? FalseAlarmParts() : AssetVariants(f.kind);
    if (std::find(variants.begin(), variants.end(), f.variant) == variants.end()) {
      r.Fail(n["variant"], "unknown " + f.kind + " variant (known: " + Join(variants) + ")");
    }
  }
  f.id = r.String(n["id"]);
  const bool id_ok = std::all_of(f.id.begin(), f.id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (!id_ok) r.Fail(n["id"], "id may hold only letters, digits, '_' and '-'");
  const YAML::Node pose = n["pose"];
  r.CheckMap(pose, {"x", "y", "z", "yaw_deg"}, {"x", "y"}, "pose");
  f.p_W.x() = r.Double(pose["x"]);
  f.p_W.y() = r.Double(pose["y"]);
  if (pose["z"]) f.p_W.z() = r.Double(pose["z"]);
  if (pose["yaw_deg"]) f.yaw_deg = r.Double(pose["yaw_deg"]);
  if (f.p_W.z() < 0 || f.p_W.z() > 10) r.Fail(pose["z"], "z must be in [0, 10] metres");
  if (n["head_yaw_deg"]) {
    f.head_yaw_deg = r.Double(n["head_yaw_deg"]);
    if (std::abs(f.head_yaw_deg) > 90)
      r.Fail(n["head_yaw_deg"], "head_yaw_deg must be in [-90, 90]");
  }
  if (n["head_pitch_deg"]) {
    f.head_pitch_deg = r.Double(n["head_pitch_deg"]);
    if (std::abs(f.head_pitch_deg) > 60)
      r.Fail(n["head_pitch_deg"], "head_pitch_deg must be in [-60, 60]");
  }
  if (n["params"]) {
    const YAML::Node p = n["params"];
    if (!p.IsMap()) r.Fail(p, "params must be a map of names to numbers");
    for (auto it = p.begin(); it != p.end(); ++it) {
      const std::string key = r.String(it->first);
      f.params[key] = r.Double(it->second);
    }
  }
  return f;
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& file) {
  const YamlReader r = YamlReader::Throwing<ScenarioError>(file);
  const YAML::Node root = r.Parse(yaml_text);
  if (!root.IsDefined() || root.IsNull()) throw ScenarioError(file + ":1:1: empty scenario file");
  r.CheckMap(root,
             {"world", "seed", "world_options", "objects", "robots", "sensors", "corruptions",
              "duration_s", "expectations", "mapping", "description", "sim_fog"},
             {"world", "seed"}, "scenario");
  Scenario s;
  s.file = file;
  s.root = root;
  s.world = r.String(root["world"]);
  std::vector<std::string> names;
  for (const auto& w : ListWorlds()) names.push_back(w.name);
  if (std::find(names.begin(), names.end(), s.world) == names.end()) {
    r.Fail(root["world"], "unknown world (known: " + Join(names) + ")");
  }
  s.seed = r.Uint64(root["seed"]);
  if (root["description"]) s.description = r.String(root["description"]);
  WorldOptions& o = s.world_options;
  if (const YAML::Node wo = root["world_options"]) {
    r.CheckMap(wo,
               {"victims", "chairs", "plants", "clutter", "lighting", "time_of_day_h", "layout"},
               {}, "world_options");
    auto count = [&](const char* key, std::optional<int>& out) {
      if (!wo[key]) return;
      const int64_t v = r.Int(wo[key]);
      if (v < 0 || v > 200) r.Fail(wo[key], std::string(key) + " must be in [0, 200]");
      out = static_cast<int>(v);
    };
    count("victims", o.victims);
    count("chairs", o.chairs);
    count("plants", o.plants);
    count("clutter", o.clutter);
    if (wo["lighting"]) {
      o.lighting = r.String(wo["lighting"]);
      if (*o.lighting != "sun" && *o.lighting != "lamps" && *o.lighting != "emergency") {
        r.Fail(wo["lighting"], "lighting must be sun, lamps or emergency");
      }
    }
    if (wo["time_of_day_h"]) {
      o.time_of_day_h = r.Double(wo["time_of_day_h"]);
      if (*o.time_of_day_h < 5 || *o.time_of_day_h > 19)
        r.Fail(wo["time_of_day_h"], "time_of_day_h must be in [5, 19]");
    }
    if (wo["layout"]) {
      o.layout = r.String(wo["layout"]);
      const internal::WorldTemplate t =
          internal::LoadWorldTemplate(WorldsDir() / (s.world + ".yaml"));
      if (std::find(t.variants.begin(), t.variants.end(), *o.layout) == t.variants.end()) {
        r.Fail(wo["layout"],
               "unknown layout of world '" + s.world + "' (known: " + Join(t.variants) + ")");
      }
    }
  }
  if (const YAML::Node objs = root["objects"]) {
    if (!objs.IsSequence()) r.Fail(objs, "objects must be a list");
    auto kinds = AssetKinds();
    kinds.push_back("false_alarm");  // scenes/false_alarm.h: for the VictimSensor only
    for (const auto& n : objs) {
      FixedObject f = ParseObject(r, n, kinds);
      for (const auto& prev : o.fixed) {
        if (prev.kind == f.kind && prev.id == f.id)
          r.Fail(n["id"], "duplicate object '" + f.kind + ":" + f.id + "'");
      }
      o.fixed.push_back(std::move(f));
    }
  }
  // Sections read by other modules (robots: scenes/robots_config.h, sensors:
  // sensor/sensor_registry.h) are kept raw: only their outer shape is checked here.
  if (root["robots"]) {
    s.robots = root["robots"];
    if (!s.robots.IsSequence()) r.Fail(s.robots, "robots must be a list");
  }
  if (root["sensors"]) {
    s.sensors = root["sensors"];
    if (!s.sensors.IsSequence() && !s.sensors.IsMap())
      r.Fail(s.sensors, "sensors must be a list or a map");
  }
  if (root["corruptions"]) {
    s.corruptions = root["corruptions"];
    if (!s.corruptions.IsSequence()) r.Fail(s.corruptions, "corruptions must be a list");
  }
  if (root["expectations"]) {
    s.expectations = root["expectations"];
    if (!s.expectations.IsMap() && !s.expectations.IsNull()) {
      r.Fail(s.expectations, "expectations must be a map of name: bound (docs/ci.md)");
    }
  }
  if (root["mapping"]) {
    s.mapping = root["mapping"];
    if (!s.mapping.IsMap()) r.Fail(s.mapping, "mapping must be a map");
  }
  if (const YAML::Node fog = root["sim_fog"]) {
    const YamlMap fm = r.Map(fog, "sim_fog", {"visibility_m", "rgb"}, {"visibility_m"});
    SimFogOptions f;
    f.visibility_m = fm.Double("visibility_m", f.visibility_m);
    if (fm.Has("rgb")) {
      const YAML::Node c = fm["rgb"];
      if (!c.IsSequence() || c.size() != 3) r.Fail(c, "rgb: expected [R, G, B] grey levels");
      for (int i = 0; i < 3; ++i) f.rgb[i] = r.DoubleIn(c[i], 0, 255, "rgb");
    }
    fm.Validate([&] { f.Validate(); });
    s.sim_fog = f;
  }
  if (root["duration_s"]) {
    s.duration_s = r.Double(root["duration_s"]);
    if (!(s.duration_s > 0 && s.duration_s <= 86400))
      r.Fail(root["duration_s"], "duration_s must be in (0, 86400]");
  }
  return s;
}

Scenario LoadScenario(const std::filesystem::path& file) {
  std::string why;
  const std::optional<std::string> text = TryReadFile(file, &why);
  if (!text) throw ScenarioError(file.string() + ": cannot read scenario file (" + why + ")");
  return ParseScenario(*text, file.string());
}

BuiltScene BuildScenario(const Scenario& scenario) {
  try {
    return BuildWorld(scenario.world, scenario.seed, scenario.world_options);
  } catch (const WorldError& e) {
    const std::string msg = e.what();
    throw ScenarioError(msg.rfind(scenario.file, 0) == 0 ? msg : scenario.file + ": " + msg);
  }
}

}  // namespace mjr::scenes
