#pragma once
// Corruptions added to generated images: a generate config's `corruptions:` section
// (docs/dataset.md). Two forms:
//
//   corruptions:                        # a pipeline: every image, every stage, in order
//     - {name: depth_haze, visibility_m: 15}
//     - {name: gaussian_noise, severity: 1}
//
//   corruptions:                        # augmentation: a share of the images, one each
//     share: 0.5                        # probability that an image is corrupted, (0, 1]
//     one_of: [speckle_noise, gaussian_blur, depth_haze]
//     severities: [1, 5]                # drawn uniformly, whole numbers (or one number)
//
// The corruption is applied to the written image after the camera's exposure, with the
// view's metric depth; boxes, masks and every label are those of the clean render (no
// corruption moves a pixel). Each corrupted image's record lists what was applied.
//
// Determinism: the augmentation's choice for image `index` draws from
// Rng::Derive(run_seed, "corruptions/pick", index) and the corruption itself from
// Rng::Derive(run_seed, "corruptions/<name>", index); the pipeline form runs
// CorruptionPipeline::Apply with seed Rng::Derive(run_seed, "corruptions").NextU64(). Every
// other stream of the generator is untouched, so a corrupted set shows the same views, scenes
// and labels as the same config without the section.

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sensor/corruption_pipeline.h"

namespace YAML {
class Node;
}

namespace mjr {
class YamlReader;
}

namespace mjr::training {

/// One corruption applied to an image, as its record lists it.
struct AppliedCorruption {
  std::string name;
  int severity = -1;  ///< -1: explicit parameters (a pipeline stage without a severity)
};

class DatasetCorruptions {
 public:
  /// None: Apply() copies.
  DatasetCorruptions() = default;
  /// The pipeline form.
  explicit DatasetCorruptions(sensor::CorruptionPipeline pipeline);
  /// The augmentation form. Throws std::invalid_argument naming a bad value.
  DatasetCorruptions(std::vector<std::string> one_of, double share, int severity_lo,
                     int severity_hi);

  /// Reads either form (null or absent: none). Errors go through `reader` with
  /// file:line:column.
  static DatasetCorruptions FromYaml(const YamlReader& reader, const YAML::Node& node);
  /// Inverse of ToJson(). Throws std::runtime_error naming `source`.
  static DatasetCorruptions FromJson(const nlohmann::json& j, const std::string& source);
  /// The pipeline's stages (a list) or {share, one_of, severities} (manifest.json).
  nlohmann::ordered_json ToJson() const;

  /// True when no image is ever changed.
  bool empty() const;
  /// True when some corruption it may apply needs the view's metric depth.
  bool needs_depth() const;

  /// Corrupts image `index` (CV_8UC3 BGR); `depth_m` (CV_32FC1, metres) is required when
  /// needs_depth(). `applied` receives what was done (empty when the image was left clean).
  /// `fovy_deg` > 0 is the camera's vertical field of view, given to the corruptions that
  /// take one and were not given it (CorruptionPipeline::ForCamera); 0 leaves their default.
  cv::Mat Apply(const cv::Mat& bgr, const cv::Mat* depth_m, uint64_t run_seed, uint64_t index,
                std::vector<AppliedCorruption>* applied, double fovy_deg = 0) const;

 private:
  sensor::CorruptionPipeline pipeline_;
  std::vector<std::string> one_of_;
  double share_ = 0;
  int severity_lo_ = 1, severity_hi_ = sensor::kMaxSeverity;
};

}  // namespace mjr::training
