#pragma once
// A pipeline of named corruption stages (sensor/corruption.h), read from YAML, applied in
// order to each camera frame. The file (or a scenario's `corruptions:`) is a list:
//
//   - {name: depth_haze, visibility_m: 15}                 # explicit parameters
//   - {name: motion_blur, severity: 2, angle_deg: 30}      # severity, one parameter replaced
//   - {name: gaussian_noise, severity: 2}                  # ImageNet-C's severity 2
//   - {name: jpeg, severity: 0}                            # off: kept, does nothing
//
// The rule: every stage states its strength.
// - `severity` 1..5 takes the corruption's tabled parameters; any parameter given beside it
//   replaces that one.
// - Without a severity, every required parameter of the corruption must be given.
// - `severity: 0` turns the stage off and takes no parameters.
// - A plain name (`- jpeg`) is an error: nothing says how strong it is.
// Unknown names and keys, and values outside their range, fail with the project's
// "file:line:column: message (value 'x')".
//
// Determinism: stage i (from 0) of frame `index` draws from
//   Rng::Derive(seed, "corruption/<i>/<name>", index)
// so a frame's result depends on (seed, index, the stages) only, and changing one stage
// leaves the draws of the others as they were.

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/random.h"
#include "sensor/corruption.h"

namespace YAML {
class Node;
}

namespace mjr {
class YamlReader;
}

namespace mjr::sensor {

/// One stage of a pipeline.
struct CorruptionStage {
  std::string name;         ///< a name of CorruptionNames()
  int severity = -1;        ///< 0..5 as given; -1 when only parameters were given
  CorruptionParams params;  ///< the parameters it runs with (unused when off)
  std::string where;        ///< "file:line:column" it was read from, for messages; may be ""

  bool off() const { return severity == 0; }
};

/// Stages applied in order. Immutable once built; Apply() is const and thread-safe.
class CorruptionPipeline {
 public:
  /// No stages: Apply() copies the image.
  CorruptionPipeline() = default;
  /// Checks every stage that is on (name, parameters). Throws std::invalid_argument naming
  /// the stage and the bad value.
  explicit CorruptionPipeline(std::vector<CorruptionStage> stages);

  /// Reads a YAML list of stages (a scenario's `corruptions:`; null or absent = no
  /// stages). Errors are raised through `reader` as "file:line:column: message (value 'x')".
  static CorruptionPipeline FromYaml(const YamlReader& reader, const YAML::Node& list);
  /// Parses YAML text that must be a list of stages; `file` names it in messages. Throws
  /// mjr::YamlError.
  static CorruptionPipeline Parse(const std::string& yaml_text, const std::string& file);
  /// Reads a pipeline file. Throws mjr::YamlError naming the file.
  static CorruptionPipeline Load(const std::filesystem::path& file);

  const std::vector<CorruptionStage>& stages() const { return stages_; }
  /// True when no stage is on: Apply() would only copy.
  bool empty() const;
  /// True when some stage that is on needs the metric depth image.
  bool needs_depth() const;

  /// This pipeline for a camera of vertical field of view `fovy_deg` (degrees, in [1, 170]):
  /// every stage that is on and takes a `fovy_deg` parameter (dust_particles: a mote's size
  /// in pixels follows the focal length) and was not given one gets the camera's. Throws
  /// std::invalid_argument for a field of view out of range.
  CorruptionPipeline ForCamera(double fovy_deg) const;
  /// The same for one corruption's parameters.
  static void AddCameraFov(const std::string& name, double fovy_deg, CorruptionParams* params);

  /// The generator of stage `stage` (from 0) called `name` for frame `index`.
  static Rng StageRng(uint64_t seed, size_t stage, const std::string& name, uint64_t index);

  /// Runs the stages in order on `image` (CV_8UC3 BGR or CV_8UC1); `depth_m` (CV_32FC1,
  /// metres, the image's size) is needed when needs_depth(). Throws std::invalid_argument
  /// naming the stage (its file:line:column when read from YAML) and the problem.
  cv::Mat Apply(const cv::Mat& image, const cv::Mat* depth_m, uint64_t seed, uint64_t index) const;
  /// Apply() on an image whose channels are R, G, B (the renderer's order): the same
  /// result as Apply() on its BGR copy, returned as R, G, B.
  cv::Mat ApplyRgb(const cv::Mat& rgb, const cv::Mat* depth_m, uint64_t seed, uint64_t index) const;

  /// [{name, severity (when given), the parameters it runs with}, ...]
  nlohmann::ordered_json ToJson() const;

 private:
  std::vector<CorruptionStage> stages_;
};

}  // namespace mjr::sensor
