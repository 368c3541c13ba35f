#include "sensor/corruption_pipeline.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/yaml_reader.h"

namespace mjr::sensor {
namespace {

std::string Keys(const CorruptionInfo& info) {
  std::string s;
  for (const CorruptionParameter& q : info.parameters) s += (s.empty() ? "" : ", ") + q.key;
  return s;
}

std::string KnownNames() {
  std::string s;
  for (const std::string& n : CorruptionNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// "file:l:c: corruption stage 2" or "corruption stage 2" (1-based for people).
std::string StageLabel(const CorruptionStage& s, size_t i) {
  const std::string label = "corruption stage " + std::to_string(i + 1);
  return s.where.empty() ? label : s.where + ": " + label;
}

// The numbers of parameter `q` at `v`, checked in the file's terms.
std::vector<double> ReadParameter(const YamlReader& reader, const YAML::Node& v,
                                  const CorruptionParameter& q) {
  auto one = [&](const YAML::Node& n) {
    return q.integer ? static_cast<double>(reader.IntIn(n, static_cast<int64_t>(q.lo),
                                                        static_cast<int64_t>(q.hi), q.key))
                     : reader.DoubleIn(n, q.lo, q.hi, q.key);
  };
  if (q.size == 1) return {one(v)};
  if (!v.IsSequence() || static_cast<int>(v.size()) != q.size)
    reader.Fail(v, q.key + ": expected a list of " + std::to_string(q.size) + " numbers");
  std::vector<double> out;
  for (const YAML::Node& e : v) out.push_back(one(e));
  return out;
}

// A pipeline file's root: a list of stages.
CorruptionPipeline FromRoot(const YamlReader& reader, const YAML::Node& root) {
  if (!root.IsSequence()) {
    reader.Fail(root,
                "a corruption pipeline file must be a list of stages, e.g. "
                "- {name: gaussian_noise, severity: 2}");
  }
  return CorruptionPipeline::FromYaml(reader, root);
}

}  // namespace

CorruptionPipeline::CorruptionPipeline(std::vector<CorruptionStage> stages)
    : stages_(std::move(stages)) {
  for (size_t i = 0; i < stages_.size(); ++i) {
    const CorruptionStage& s = stages_[i];
    try {
      FindCorruption(s.name);
      if (s.severity < -1 || s.severity > kMaxSeverity) {
        throw std::invalid_argument("severity (" + std::to_string(s.severity) +
                                    ") must be within [0, 5] (or -1: parameters only)");
      }
      if (!s.off()) ValidateCorruptionParams(s.name, s.params);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(StageLabel(s, i) + " (" + s.name + "): " + e.what());
    }
  }
}

CorruptionPipeline CorruptionPipeline::FromYaml(const YamlReader& reader, const YAML::Node& list) {
  if (!list.IsDefined() || list.IsNull()) return {};
  if (!list.IsSequence()) reader.Fail(list, "corruptions must be a list of stages");
  std::vector<CorruptionStage> stages;
  for (const YAML::Node& n : list) {
    if (n.IsScalar()) {
      reader.Fail(n, "a corruption stage must say how strong it is: write {name: " + n.Scalar() +
                         ", severity: 1..5} or give its parameters");
    }
    if (!n.IsMap()) reader.Fail(n, "a corruption stage must be a map {name: ..., severity: ...}");
    const YAML::Node name_node = n["name"];
    if (!name_node.IsDefined())
      reader.FailAt(n.Mark(), "corruption stage: missing required key 'name'");
    CorruptionStage s;
    s.name = reader.String(name_node, "name");
    s.where = reader.Where(n);
    const CorruptionInfo* info = nullptr;
    try {
      info = &FindCorruption(s.name);
    } catch (const std::invalid_argument&) {
      reader.Fail(name_node, "unknown corruption (known: " + KnownNames() + ")");
    }
    std::set<std::string> allowed = {"name", "severity"};
    for (const CorruptionParameter& q : info->parameters) allowed.insert(q.key);
    const YamlMap m = reader.Map(n, "corruption stage '" + s.name + "'", allowed, {"name"});

    CorruptionParams given;
    for (const CorruptionParameter& q : info->parameters) {
      if (m.Has(q.key)) given[q.key] = ReadParameter(reader, m[q.key], q);
    }
    if (m.Has("severity")) s.severity = m.Int("severity", 0, 0, kMaxSeverity);
    if (s.severity == 0 && !given.empty()) {
      reader.Fail(m["severity"],
                  "severity 0 turns the stage off; remove its parameters or give severity 1..5");
    }
    if (s.severity < 0 && given.empty()) {
      reader.Fail(name_node, "corruption stage needs a severity (0..5) or its parameters (" +
                                 Keys(*info) + ")");
    }
    if (s.severity > 0) s.params = SeverityParams(s.name, s.severity);
    for (auto& [key, values] : given) s.params[key] = values;
    if (!s.off()) {
      for (const CorruptionParameter& q : info->parameters) {
        if (q.required && !s.params.count(q.key)) {
          reader.Fail(name_node, "corruption stage without a severity needs '" + q.key +
                                     "' (its parameters: " + Keys(*info) + ")");
        }
      }
    }
    stages.push_back(std::move(s));
  }
  return CorruptionPipeline(std::move(stages));
}

CorruptionPipeline CorruptionPipeline::Parse(const std::string& yaml_text,
                                             const std::string& file) {
  const YamlReader reader(file);
  return FromRoot(reader, reader.Parse(yaml_text));
}

CorruptionPipeline CorruptionPipeline::Load(const std::filesystem::path& file) {
  const YamlReader reader(file.string());
  return FromRoot(reader, reader.Load("corruption pipeline"));
}

bool CorruptionPipeline::needs_depth() const {
  return std::any_of(stages_.begin(), stages_.end(), [](const CorruptionStage& s) {
    return !s.off() && FindCorruption(s.name).needs_depth;
  });
}

void CorruptionPipeline::AddCameraFov(const std::string& name, double fovy_deg,
                                      CorruptionParams* params) {
  if (!(fovy_deg >= 1 && fovy_deg <= 170)) {
    throw std::invalid_argument("camera field of view " + std::to_string(fovy_deg) +
                                " deg is outside [1, 170]");
  }
  const std::vector<CorruptionParameter>& keys = FindCorruption(name).parameters;
  const bool takes_fov = std::any_of(keys.begin(), keys.end(), [](const CorruptionParameter& k) {
    return k.key == "fovy_deg";
  });
  if (takes_fov && params->count("fovy_deg") == 0) (*params)["fovy_deg"] = {fovy_deg};
}

CorruptionPipeline CorruptionPipeline::ForCamera(double fovy_deg) const {
  CorruptionPipeline out = *this;
  for (CorruptionStage& s : out.stages_) {
    if (!s.off()) AddCameraFov(s.name, fovy_deg, &s.params);
  }
  return out;
}

Rng CorruptionPipeline::StageRng(uint64_t seed, size_t stage, const std::string& name,
                                 uint64_t index) {
  return Rng::Derive(seed, "corruption/" + std::to_string(stage) + "/" + name, index);
}

cv::Mat CorruptionPipeline::Apply(const cv::Mat& image, const cv::Mat* depth_m, uint64_t seed,
                                  uint64_t index) const {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw std::invalid_argument(
        "corruption pipeline: expected an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image, got " +
        (image.empty() ? std::string("an empty one") : cv::typeToString(image.type())));
  }
  cv::Mat out = image.clone();
  for (size_t i = 0; i < stages_.size(); ++i) {
    const CorruptionStage& s = stages_[i];
    if (s.off()) continue;
    Rng rng = StageRng(seed, i, s.name, index);
    try {
      out = Corrupt(s.name, out, s.params, rng, depth_m);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(StageLabel(s, i) + ": " + e.what());
    }
  }
  return out;
}

bool CorruptionPipeline::empty() const {
  return std::all_of(stages_.begin(), stages_.end(),
                     [](const CorruptionStage& s) { return s.off(); });
}

cv::Mat CorruptionPipeline::ApplyRgb(const cv::Mat& rgb, const cv::Mat* depth_m, uint64_t seed,
                                     uint64_t index) const {
  if (rgb.type() != CV_8UC3) return Apply(rgb, depth_m, seed, index);  // Apply() names it
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat out = Apply(bgr, depth_m, seed, index);
  cv::cvtColor(out, out, cv::COLOR_BGR2RGB);
  return out;
}

nlohmann::ordered_json CorruptionPipeline::ToJson() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CorruptionStage& s : stages_) {
    nlohmann::ordered_json j = {{"name", s.name}};
    if (s.severity >= 0) j["severity"] = s.severity;
    if (!s.off()) {
      const CorruptionInfo& info = FindCorruption(s.name);
      for (const auto& [key, values] : s.params) {
        // Whole-number parameters as integers, so that the JSON reads back as YAML.
        const auto q = std::find_if(info.parameters.begin(), info.parameters.end(),
                                    [&k = key](const CorruptionParameter& p) { return p.key == k; });
        auto value = [&](double v) {
          return q != info.parameters.end() && q->integer
                     ? nlohmann::ordered_json(static_cast<long long>(std::llround(v)))
                     : nlohmann::ordered_json(v);
        };
        if (values.size() == 1) {
          j[key] = value(values[0]);
        } else {
          nlohmann::ordered_json list = nlohmann::ordered_json::array();
          for (const double v : values) list.push_back(value(v));
          j[key] = list;
        }
      }
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace mjr::sensor
