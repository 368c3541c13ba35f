#include "training/dataset/dataset_config.h"

#include <algorithm>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/file_io.h"
#include "common/yaml_reader.h"
#include "training/dataset/classes.h"

namespace mjr::training {
namespace {

void ParseViewpoint(const YamlReader& c, const YAML::Node& n, ViewpointOptions* v) {
  c.CheckMap(n,
             {"height_m", "min_distance_m", "max_box_fraction", "aim_jitter_deg", "clearance_m",
              "images_per_scene", "max_attempts"},
             {}, "viewpoint");
  if (n["height_m"]) {
    const auto r = c.Range(n["height_m"], "viewpoint.height_m");
    c.Require(r.first > 0, n["height_m"], "viewpoint.height_m: must be above 0 m");
    v->height_min_m = r.first;
    v->height_max_m = r.second;
  }
  if (const auto x = n["min_distance_m"]) {
    v->min_distance_m = c.Double(x, "viewpoint.min_distance_m");
    c.Require(v->min_distance_m > 0, x, "viewpoint.min_distance_m: must be > 0");
  }
  if (const auto x = n["max_box_fraction"]) {
    v->max_box_fraction = c.Double(x, "viewpoint.max_box_fraction");
    c.Require(v->max_box_fraction > 0 && v->max_box_fraction <= 1, x,
              "viewpoint.max_box_fraction: must be in (0, 1]");
  }
  if (const auto x = n["aim_jitter_deg"]) {
    v->aim_jitter_deg = c.Double(x, "viewpoint.aim_jitter_deg");
    c.Require(v->aim_jitter_deg >= 0 && v->aim_jitter_deg <= 45, x,
              "viewpoint.aim_jitter_deg: must be in [0, 45]");
  }
  if (const auto x = n["clearance_m"]) {
    v->clearance_m = c.Double(x, "viewpoint.clearance_m");
    c.Require(v->clearance_m >= 0, x, "viewpoint.clearance_m: must be >= 0");
  }
  if (const auto x = n["images_per_scene"]) {
    v->images_per_scene = c.Int(x, "viewpoint.images_per_scene");
    c.Require(v->images_per_scene >= 1, x, "viewpoint.images_per_scene: must be >= 1");
  }
  if (const auto x = n["max_attempts"]) {
    v->max_attempts = c.Int(x, "viewpoint.max_attempts");
    c.Require(v->max_attempts >= 1, x, "viewpoint.max_attempts: must be >= 1");
  }
}

void ParseFilters(const YamlReader& c, const YAML::Node& n, FilterOptions* f) {
  c.CheckMap(n, {"min_box_px", "min_visible_fraction", "max_truncation", "yaw_bins"}, {},
             "filters");
  if (const auto x = n["min_box_px"]) {
    f->min_box_px = c.Int(x, "filters.min_box_px");
    c.Require(f->min_box_px >= 1, x, "filters.min_box_px: must be >= 1");
  }
  if (const auto x = n["min_visible_fraction"]) {
    f->min_visible_fraction = c.Double(x, "filters.min_visible_fraction");
    c.Require(f->min_visible_fraction >= 0 && f->min_visible_fraction <= 1, x,
              "filters.min_visible_fraction: must be in [0, 1]");
  }
  if (const auto x = n["max_truncation"]) {
    f->max_truncation = c.Double(x, "filters.max_truncation");
    c.Require(f->max_truncation >= 0 && f->max_truncation <= 1, x,
              "filters.max_truncation: must be in [0, 1]");
  }
  if (const auto x = n["yaw_bins"]) {
    if (!x.IsMap()) c.Fail(x, std::string("filters.yaw_bins") + " must be a map");
    for (const auto& kv : x) {
      c.Require(kv.first.IsScalar(), kv.first, "filters.yaw_bins: keys must be class names");
      const std::string k = kv.first.Scalar();
      const int ci = ClassIndex(k);
      c.Require(ci >= 0 && (ClassTable()[ci].source == ClassSource::kHeadUpright ||
                            ClassTable()[ci].source == ClassSource::kHeadLying),
                kv.first,
                "filters.yaw_bins: '" + k +
                    "' is not a face class (face_frontal, face_left, face_right, face_lying)");
      const auto r = c.Range(kv.second, "filters.yaw_bins." + k);
      c.Require(r.first >= -180 && r.second <= 180, kv.second,
                "filters.yaw_bins." + k + ": bounds must lie in [-180, 180] degrees");
      f->yaw_bins[k] = r;
    }
  }
}

}  // namespace

void DatasetConfig::Validate() const {
  auto fail = [](const std::string& s) { throw ConfigError("dataset config: " + s); };
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    fail("image size " + std::to_string(width) + "x" + std::to_string(height) +
         " outside 16..4096");
  }
  if (!(fovy_deg > 1 && fovy_deg < 170))
    fail("fovy_deg " + std::to_string(fovy_deg) + " outside (1, 170)");
  if (worlds.empty()) fail("no worlds");
  if (classes.empty()) fail("no classes");
  std::set<std::string> seen;
  for (const auto& cc : classes) {
    if (ClassIndex(cc.name) < 0)
      fail("unknown class '" + cc.name + "' (known: " + ClassNames() + ")");
    if (!seen.insert(cc.name).second) fail("class '" + cc.name + "' listed twice");
    if (cc.positives < 0 || cc.negatives < 0) fail("negative count for class '" + cc.name + "'");
  }
  if (viewpoint.height_min_m > viewpoint.height_max_m) fail("viewpoint height range inverted");
}

void DatasetConfig::OverrideCounts(int count) {
  if (count < 0) throw ConfigError("--count: must be >= 0, got " + std::to_string(count));
  for (auto& c : classes) {
    c.positives = count;
    if (c.negatives > 0) c.negatives = count;
  }
}

std::pair<double, double> DatasetConfig::YawBin(const std::string& name) const {
  const auto it = filters.yaw_bins.find(name);
  if (it != filters.yaw_bins.end()) return it->second;
  const ClassSpec& s = ClassTable()[ClassIndex(name)];
  return {s.yaw_min_deg, s.yaw_max_deg};
}

nlohmann::ordered_json DatasetConfig::ToJson() const {
  nlohmann::ordered_json j;
  j["name"] = name;
  j["image"] = {{"width", width}, {"height", height}, {"fovy_deg", fovy_deg}, {"shadows", shadows}};
  j["worlds"] = worlds;
  nlohmann::ordered_json cl = nlohmann::ordered_json::array();
  for (const auto& c : classes) {
    cl.push_back({{"name", c.name}, {"positives", c.positives}, {"negatives", c.negatives}});
  }
  j["classes"] = cl;
  j["viewpoint"] = {{"height_m", {viewpoint.height_min_m, viewpoint.height_max_m}},
                    {"min_distance_m", viewpoint.min_distance_m},
                    {"max_box_fraction", viewpoint.max_box_fraction},
                    {"aim_jitter_deg", viewpoint.aim_jitter_deg},
                    {"clearance_m", viewpoint.clearance_m},
                    {"images_per_scene", viewpoint.images_per_scene},
                    {"max_attempts", viewpoint.max_attempts}};
  nlohmann::ordered_json bins = nlohmann::ordered_json::object();
  for (const auto& c : classes) {
    const ClassSource source = ClassTable()[ClassIndex(c.name)].source;
    // Lying faces take any yaw unless a bin was set; only a set one is written.
    if (source == ClassSource::kHeadUpright ||
        (source == ClassSource::kHeadLying && filters.yaw_bins.count(c.name))) {
      const auto b = YawBin(c.name);
      bins[c.name] = {b.first, b.second};
    }
  }
  j["filters"] = {{"min_box_px", filters.min_box_px},
                  {"min_visible_fraction", filters.min_visible_fraction},
                  {"max_truncation", filters.max_truncation},
                  {"yaw_bins", bins}};
  j["randomise"] = {{"lighting", randomise.lighting}, {"colours", randomise.colours}};
  j["exposure"] = exposure.ToJson();
  j["negatives_dir"] = negatives_dir;
  // Written only when set, so the manifests of uncorrupted sets keep their bytes.
  if (!corruptions.empty()) j["corruptions"] = corruptions.ToJson();
  return j;
}

DatasetConfig DatasetConfig::FromJson(const nlohmann::json& j, const std::string& source) {
  try {
    DatasetConfig c;
    c.name = j.at("name").get<std::string>();
    const auto& im = j.at("image");
    c.width = im.at("width").get<int>();
    c.height = im.at("height").get<int>();
    c.fovy_deg = im.at("fovy_deg").get<double>();
    c.shadows = im.at("shadows").get<bool>();
    c.worlds = j.at("worlds").get<std::vector<std::string>>();
    for (const auto& x : j.at("classes")) {
      c.classes.push_back({x.at("name").get<std::string>(), x.at("positives").get<int>(),
                           x.at("negatives").get<int>()});
    }
    const auto& v = j.at("viewpoint");
    c.viewpoint.height_min_m = v.at("height_m").at(0).get<double>();
    c.viewpoint.height_max_m = v.at("height_m").at(1).get<double>();
    c.viewpoint.min_distance_m = v.at("min_distance_m").get<double>();
    c.viewpoint.max_box_fraction = v.at("max_box_fraction").get<double>();
    c.viewpoint.aim_jitter_deg = v.at("aim_jitter_deg").get<double>();
    c.viewpoint.clearance_m = v.at("clearance_m").get<double>();
    c.viewpoint.images_per_scene = v.at("images_per_scene").get<int>();
    c.viewpoint.max_attempts = v.at("max_attempts").get<int>();
    const auto& f = j.at("filters");
    c.filters.min_box_px = f.at("min_box_px").get<int>();
    c.filters.min_visible_fraction = f.at("min_visible_fraction").get<double>();
    c.filters.max_truncation = f.at("max_truncation").get<double>();
    for (const auto& [k, b] : f.at("yaw_bins").items()) {
      c.filters.yaw_bins[k] = {b.at(0).get<double>(), b.at(1).get<double>()};
    }
    c.randomise.lighting = j.at("randomise").at("lighting").get<bool>();
    c.randomise.colours = j.at("randomise").at("colours").get<bool>();
    c.negatives_dir = j.at("negatives_dir").get<std::string>();
    if (const auto e = j.find("exposure"); e != j.end()) {
      c.exposure = sensor::ExposureOptions::FromJson(*e, source);
    } else {
      c.exposure.enabled = false;
    }
    if (const auto x = j.find("corruptions"); x != j.end()) {
      c.corruptions = DatasetCorruptions::FromJson(*x, source);
    }
    try {
      c.Validate();
    } catch (const ConfigError& e) {
      throw ConfigError(source + ": " + e.what());
    }
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source + ": bad configuration (" + e.what() + ")");
  }
}

DatasetConfig ParseDatasetConfig(const std::string& yaml, const std::string& name,
                                 const std::filesystem::path& base_dir) {
  const YamlReader c = YamlReader::Throwing<ConfigError>(name);
  const YAML::Node root = c.Parse(yaml);
  c.CheckMap(
      root,
      {"name", "image", "worlds", "classes", "viewpoint", "filters", "randomise", "exposure",
       "corruptions", "negatives_dir"},
      {}, "the top level");
  DatasetConfig cfg;
  if (const auto x = root["name"]) cfg.name = c.String(x, "name");
  if (const auto im = root["image"]) {
    c.CheckMap(im, {"width", "height", "fovy_deg", "shadows"}, {}, "image");
    if (const auto x = im["width"]) {
      cfg.width = c.Int(x, "image.width");
      c.Require(cfg.width >= 16 && cfg.width <= 4096, x, "image.width: must be in 16..4096");
    }
    if (const auto x = im["height"]) {
      cfg.height = c.Int(x, "image.height");
      c.Require(cfg.height >= 16 && cfg.height <= 4096, x, "image.height: must be in 16..4096");
    }
    if (const auto x = im["fovy_deg"]) {
      cfg.fovy_deg = c.Double(x, "image.fovy_deg");
      c.Require(cfg.fovy_deg > 1 && cfg.fovy_deg < 170, x, "image.fovy_deg: must be in (1, 170)");
    }
    if (const auto x = im["shadows"]) cfg.shadows = c.Bool(x, "image.shadows");
  }
  // Worlds: a list of names / MJCF files.
  const auto w = root["worlds"];
  if (!w) throw ConfigError(name + ": missing 'worlds'");
  if (!w.IsSequence() || w.size() == 0) c.Fail(w, "worlds: expected a non-empty list");
  for (const auto& x : w) {
    const std::string s = c.String(x, "worlds");
    c.Require(!s.empty(), x, "worlds: empty name");
    if (std::filesystem::path(s).extension() == ".xml") {
      std::filesystem::path p =
          std::filesystem::path(s).is_absolute() ? std::filesystem::path(s) : base_dir / s;
      std::error_code ec;  // a name too long, say: not found, no exception
      c.Require(std::filesystem::is_regular_file(p, ec), x,
                "worlds: MJCF file not found: '" + p.string() + "'");
      cfg.world_files[s] = std::filesystem::absolute(p).lexically_normal();
    }
    cfg.worlds.push_back(s);
  }
  // Classes: a map name -> {positives, negatives}.
  const auto cl = root["classes"];
  if (!cl) throw ConfigError(name + ": missing 'classes'");
  if (!cl.IsMap() || cl.size() == 0) c.Fail(cl, "classes: expected a non-empty map");
  for (const auto& kv : cl) {
    ClassCounts cc;
    c.Require(kv.first.IsScalar(), kv.first, "classes: keys must be class names");
    cc.name = kv.first.Scalar();
    c.Require(std::none_of(cfg.classes.begin(), cfg.classes.end(),
                           [&](const ClassCounts& o) { return o.name == cc.name; }),
              kv.first, "classes: '" + cc.name + "' listed twice");
    c.Require(ClassIndex(cc.name) >= 0, kv.first,
              "classes: unknown class '" + cc.name + "' (known: " + ClassNames() + ")");
    c.CheckMap(kv.second, {"positives", "negatives"}, {}, "classes." + cc.name);
    if (const auto x = kv.second["positives"]) {
      cc.positives = c.Int(x, "classes." + cc.name + ".positives");
      c.Require(cc.positives >= 0, x, "classes." + cc.name + ".positives: must be >= 0");
    }
    if (const auto x = kv.second["negatives"]) {
      cc.negatives = c.Int(x, "classes." + cc.name + ".negatives");
      c.Require(cc.negatives >= 0, x, "classes." + cc.name + ".negatives: must be >= 0");
    }
    cfg.classes.push_back(cc);
  }
  if (const auto x = root["viewpoint"]) ParseViewpoint(c, x, &cfg.viewpoint);
  if (const auto x = root["filters"]) ParseFilters(c, x, &cfg.filters);
  if (const auto r = root["randomise"]) {
    c.CheckMap(r, {"lighting", "colours"}, {}, "randomise");
    if (const auto x = r["lighting"]) cfg.randomise.lighting = c.Bool(x, "randomise.lighting");
    if (const auto x = r["colours"]) cfg.randomise.colours = c.Bool(x, "randomise.colours");
  }
  if (const auto x = root["exposure"]) {
    cfg.exposure = sensor::ExposureOptions::FromYaml(c, x, "exposure");
  }
  if (const auto x = root["corruptions"]) cfg.corruptions = DatasetCorruptions::FromYaml(c, x);
  if (const auto x = root["negatives_dir"]) {
    cfg.negatives_dir = c.String(x, "negatives_dir");
    std::filesystem::path p = cfg.negatives_dir;
    if (p.is_relative()) p = base_dir / p;
    std::error_code ec;
    c.Require(std::filesystem::is_directory(p, ec), x,
              "negatives_dir: not a folder: '" + p.string() + "'");
    cfg.negatives_dir = std::filesystem::absolute(p).lexically_normal().string();
  }
  // The checks across sections, which know no line: their message names the file.
  try {
    cfg.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(name + ": " + e.what());
  }
  return cfg;
}

DatasetConfig LoadDatasetConfig(const std::filesystem::path& file) {
  std::string why;
  const std::optional<std::string> text = TryReadFile(file, &why);
  if (!text) throw ConfigError(file.string() + ": cannot read the configuration file (" + why + ")");
  return ParseDatasetConfig(*text, file.string(), file.parent_path());
}

}  // namespace mjr::training
