#include "training/dataset/dataset_corruptions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/yaml_reader.h"

namespace mjr::training {
namespace {

bool NeedsDepth(const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(),
                     [](const std::string& n) { return sensor::FindCorruption(n).needs_depth; });
}

}  // namespace

DatasetCorruptions::DatasetCorruptions(sensor::CorruptionPipeline pipeline)
    : pipeline_(std::move(pipeline)) {}

DatasetCorruptions::DatasetCorruptions(std::vector<std::string> one_of, double share,
                                       int severity_lo, int severity_hi)
    : one_of_(std::move(one_of)), share_(share), severity_lo_(severity_lo),
      severity_hi_(severity_hi) {
  if (one_of_.empty()) throw std::invalid_argument("corruptions.one_of: no corruption named");
  for (const std::string& n : one_of_) sensor::FindCorruption(n);  // names the unknown one
  if (!(share_ > 0 && share_ <= 1)) {
    throw std::invalid_argument("corruptions.share (" + std::to_string(share_) +
                                ") must be in (0, 1]");
  }
  if (severity_lo_ < 1 || severity_hi_ > sensor::kMaxSeverity || severity_lo_ > severity_hi_) {
    throw std::invalid_argument("corruptions.severities [" + std::to_string(severity_lo_) + ", " +
                                std::to_string(severity_hi_) + "] must lie within [1, 5]");
  }
}

DatasetCorruptions DatasetCorruptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return {};
  if (node.IsSequence()) {
    return DatasetCorruptions(sensor::CorruptionPipeline::FromYaml(reader, node));
  }
  if (!node.IsMap()) {
    reader.Fail(node,
                "corruptions: expected a list of stages or a map {share, one_of, severities}");
  }
  const YamlMap m = reader.Map(node, "corruptions", {"share", "one_of", "severities"}, {"one_of"});
  const double share = m.Has("share") ? reader.DoubleIn(m["share"], 0, 1, "corruptions.share") : 1;
  reader.Require(share > 0, m["share"], "corruptions.share: must be above 0");
  const YAML::Node names = m["one_of"];
  const std::vector<std::string> one_of = reader.Strings(names, "corruptions.one_of");
  for (size_t i = 0; i < one_of.size(); ++i) {
    try {
      sensor::FindCorruption(one_of[i]);
    } catch (const std::invalid_argument& e) {
      reader.Fail(names[i], std::string("corruptions.one_of: ") + e.what());
    }
  }
  int lo = 1, hi = sensor::kMaxSeverity;
  if (m.Has("severities")) {
    const YAML::Node s = m["severities"];
    const auto r = reader.Range(s, "corruptions.severities");
    reader.Require(r.first == std::floor(r.first) && r.second == std::floor(r.second), s,
                   "corruptions.severities: must be whole numbers");
    reader.Require(r.first >= 1 && r.second <= sensor::kMaxSeverity, s,
                   "corruptions.severities: must lie within [1, 5]");
    lo = static_cast<int>(r.first);
    hi = static_cast<int>(r.second);
  }
  return DatasetCorruptions(one_of, share, lo, hi);
}

DatasetCorruptions DatasetCorruptions::FromJson(const nlohmann::json& j,
                                                const std::string& source) {
  try {
    if (j.is_null()) return {};
    if (j.is_array()) {
      // JSON is YAML: the stages read back through the pipeline's own parser.
      return DatasetCorruptions(sensor::CorruptionPipeline::Parse(j.dump(), source));
    }
    return DatasetCorruptions(j.at("one_of").get<std::vector<std::string>>(),
                              j.at("share").get<double>(), j.at("severities").at(0).get<int>(),
                              j.at("severities").at(1).get<int>());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": bad corruptions (" + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(source + ": bad corruptions (" + e.what() + ")");
  }
}

nlohmann::ordered_json DatasetCorruptions::ToJson() const {
  if (one_of_.empty()) return pipeline_.ToJson();
  return {{"share", share_}, {"one_of", one_of_}, {"severities", {severity_lo_, severity_hi_}}};
}

bool DatasetCorruptions::empty() const { return one_of_.empty() && pipeline_.empty(); }

bool DatasetCorruptions::needs_depth() const {
  return one_of_.empty() ? pipeline_.needs_depth() : NeedsDepth(one_of_);
}

cv::Mat DatasetCorruptions::Apply(const cv::Mat& bgr, const cv::Mat* depth_m, uint64_t run_seed,
                                  uint64_t index, std::vector<AppliedCorruption>* applied,
                                  double fovy_deg) const {
  applied->clear();
  if (one_of_.empty()) {
    for (const sensor::CorruptionStage& s : pipeline_.stages()) {
      if (!s.off()) applied->push_back({s.name, s.severity});
    }
    const uint64_t seed = Rng::Derive(run_seed, "corruptions").NextU64();
    return (fovy_deg > 0 ? pipeline_.ForCamera(fovy_deg) : pipeline_).Apply(bgr, depth_m, seed, index);
  }
  Rng pick = Rng::Derive(run_seed, "corruptions/pick", index);
  // Always three draws, so the choice of one image never depends on the options' outcome.
  const bool corrupt = pick.Bernoulli(share_);
  const std::string& name =
      one_of_[static_cast<size_t>(pick.UniformInt(0, static_cast<int64_t>(one_of_.size()) - 1))];
  const int severity = static_cast<int>(pick.UniformInt(severity_lo_, severity_hi_));
  if (!corrupt) return bgr.clone();
  Rng rng = Rng::Derive(run_seed, "corruptions/" + name, index);
  applied->push_back({name, severity});
  if (fovy_deg <= 0) return sensor::Corrupt(name, bgr, severity, rng, depth_m);
  sensor::CorruptionParams params = sensor::SeverityParams(name, severity);
  sensor::CorruptionPipeline::AddCameraFov(name, fovy_deg, &params);
  return sensor::Corrupt(name, bgr, params, rng, depth_m);
}

}  // namespace mjr::training
