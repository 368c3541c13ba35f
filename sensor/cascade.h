#pragma once
// Boosted cascades of Haar or LBP features in OpenCV's format (../shared/reference/
// cascade_format.md): the model, and its XML reader and writer. A cascade written here
// loads into cv::CascadeClassifier; a cascade OpenCV ships (new format) loads here.

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace mjr::sensor {

/// A malformed cascade; what() names the file and the element, e.g.
/// "face.xml: cascade/stages/_[3]/stageThreshold: missing".
class CascadeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class CascadeFeatureType { kHaar, kLbp };

/// One weighted rectangle of a Haar feature, in window pixels. Tilted rectangles are
/// rotated by 45°: corners (x, y), (x − h, y + h), (x + w, y + w), (x + w − h, y + w + h).
struct HaarRect {
  int x = 0, y = 0, w = 0, h = 0;
  float weight = 0;
};

/// A Haar feature: the weighted sum of 2 or 3 rectangle sums.
struct HaarFeature {
  std::vector<HaarRect> rects;
  bool tilted = false;
};

/// An LBP feature: a 3×3 grid of w×h blocks whose top-left block is at (x, y); its value
/// is the 8-bit code of the outer blocks' sums compared with the centre block's.
struct LbpFeature {
  int x = 0, y = 0, w = 0, h = 0;
};

/// A node of a tree. Children > 0 are internal nodes of the same tree; children <= 0 are
/// leaves, leaf index = −child. Haar: go left when value < threshold. LBP: go left when
/// bit `code` of `subset` is set.
struct CascadeNode {
  int left = 0, right = 0;
  int feature = 0;
  double threshold = 0;         ///< Haar only
  std::array<int, 8> subset{};  ///< LBP only: 256 category bits
};

/// A weak classifier: a tree with nodes.size() + 1 leaves.
struct CascadeTree {
  std::vector<CascadeNode> nodes;
  std::vector<double> leaves;
};

/// A stage: a window passes when the sum of its trees' leaves is >= threshold (OpenCV
/// subtracts 1e-5 from the threshold when it loads the cascade, and so do we).
struct CascadeStage {
  double threshold = 0;
  std::vector<CascadeTree> trees;
};

/// The parameters a trainer records in the file (OpenCV's detector ignores them).
struct CascadeTrainingParams {
  std::string boost_type = "GAB";  ///< DAB, RAB, LB or GAB
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  double weight_trim_rate = 0.95;
  int max_depth = 1;
  int max_weak_count = 100;
  std::string haar_mode = "BASIC";  ///< BASIC, CORE or ALL (Haar only)
};

/// A whole cascade.
struct CascadeModel {
  CascadeFeatureType type = CascadeFeatureType::kHaar;
  int width = 0, height = 0;  ///< window size, pixels
  CascadeTrainingParams params;
  std::vector<CascadeStage> stages;
  std::vector<HaarFeature> haar;  ///< used when type == kHaar
  std::vector<LbpFeature> lbp;    ///< used when type == kLbp

  /// Checks what OpenCV's loader checks and what it does not (tilted geometry): window
  /// size, tree shapes, feature indices, rectangles inside the window. Throws CascadeError
  /// prefixed with `name`.
  void Validate(const std::string& name = "cascade") const;
  /// Number of features of the model's type.
  int feature_count() const {
    return static_cast<int>(type == CascadeFeatureType::kHaar ? haar.size() : lbp.size());
  }
};

/// Parses cascade XML text; `name` (a file name) starts every message. Throws CascadeError.
CascadeModel ParseCascade(const std::string& xml, const std::string& name);
/// Reads a cascade file. Throws CascadeError naming it.
CascadeModel LoadCascade(const std::filesystem::path& file);

/// The XML text of `model` in OpenCV's current format; deterministic (same model, same
/// bytes). Only the features that trees use are written, renumbered in order of first use.
std::string CascadeToXml(const CascadeModel& model);
/// Writes CascadeToXml(model) to `file` atomically. Throws OutputError.
void SaveCascade(const CascadeModel& model, const std::filesystem::path& file);

/// The cascade of the mirror image: every feature reflected about the window's vertical
/// axis (upright rectangles x → W − x − w; 45° rectangles x → W − x + 1 with w and h
/// swapped; LBP grids x → W − x − 3w with the code's bits permuted), so the window at (x, y)
/// of an image gets exactly the feature values, and the verdict, that the original cascade
/// gives the window at (image width − x − W, y) of the image mirrored left to right. A
/// left-profile cascade becomes a right-profile one. Throws CascadeError for a 45° feature
/// touching the window's left edge, whose mirror would leave the window.
CascadeModel MirrorCascade(const CascadeModel& model);

}  // namespace mjr::sensor
