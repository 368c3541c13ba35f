#pragma once
// Our multi-scale cascade detector: scans an image pyramid with a CascadeEvaluator and groups
// the accepted windows, returning exactly the rectangles (and neighbour counts) that OpenCV
// 4.6's cv::CascadeClassifier::detectMultiScale returns for the same cascade and parameters,
// CPU path (../shared/reference/cascade_format.md, "The scan in detectMultiScale").

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <vector>

#include "sensor/cascade.h"
#include "sensor/cascade_evaluator.h"

namespace mjr::sensor {

/// Edge pruning (ours; OpenCV 4 ignores CASCADE_DO_CANNY_PRUNING): windows in which too few
/// pixels are Canny edges of the original image are dropped before the cascade runs
/// (dissertation section 6.3.2).
struct EdgePruning {
  bool enabled = false;
  double canny_low = 50;     ///< cv::Canny hysteresis thresholds, grey-level gradients
  double canny_high = 150;   ///< >= canny_low
  double min_density = 0.05; ///< share of the window's pixels that must be edges, [0, 1]
};

/// The parameters of detectMultiScale, with OpenCV's defaults.
struct DetectOptions {
  double scale_factor = 1.1;  ///< ratio of consecutive pyramid scales; finite, > 1
  /// A cluster of overlapping windows is reported when it has more than this many members;
  /// 0 reports every accepted window ungrouped (duplicates included), as OpenCV does. >= 0.
  int min_neighbors = 3;
  /// Smallest window, pixels; 0 × 0 for none. Each component >= 0.
  cv::Size min_size{};
  /// Largest window, pixels; a zero width or height means the image size. Each component
  /// >= 0, and >= min_size's when both are set.
  cv::Size max_size{};
  EdgePruning edges;  ///< off by default (OpenCV's behaviour)

  /// Throws std::invalid_argument naming the bad field and its value.
  void Validate() const;
  /// {scale_factor, min_neighbors, min_size [w, h], max_size [w, h], edge_pruning,
  /// canny_low, canny_high, min_edge_density}, in that order.
  nlohmann::ordered_json ToJson() const;
};

/// One detection: a cluster of accepted windows.
struct Detection {
  cv::Rect box;       ///< pixels, clipped to the image
  int neighbors = 0;  ///< windows in the cluster (1 when min_neighbors is 0)
  /// OpenCV's level weight (detectMultiScale3 with outputRejectLevels): the largest sum of
  /// the last stage over the cluster's windows. Higher is more confident.
  double score = 0;
};

/// A prefilter the caller derives from the image (the vision sensor's skin check: its
/// candidates are the pixels of skin chroma and those too dark or clipped to judge): a
/// window whose central part holds too small a share of candidate pixels is dropped before
/// the cascade runs, as edge pruning drops one with too few edges.
/// Made once per image (Of), it serves every cascade scanned on that image.
struct WindowMask {
  cv::Mat integral;      ///< CV_32S, one row and column larger than the image: candidates
  double centre = 0.6;   ///< middle share of the window's sides that is counted, (0, 1]
  double min_share = 0;  ///< share of the counted pixels that must be candidates, [0, 1]

  /// From `candidates` (CV_8UC1; nonzero = candidate pixel).
  static WindowMask Of(const cv::Mat& candidates, double centre, double min_share);
};

/// What a detection scanned.
struct DetectStats {
  long windows = 0;  ///< window positions visited, over all scales
  /// Of them, dropped by edge pruning before the cascade (each such window also skips the
  /// next position, as a first-stage rejection does).
  long pruned = 0;
  long masked = 0;  ///< dropped by the WindowMask (each also skips the next position)
};

class CascadeDetector;

/// The pyramid levels of one grey image, made once for several cascades that scan it: each
/// would otherwise resize and integrate the image at every one of its scales itself (seven
/// cascades on a 400 x 300 frame: seven pyramids). A level is the image resized to the
/// level's size with the filter the detector uses and its integral images, exactly as the
/// detector makes them, so a scan gives the same detections with or without it.
class ImagePyramid {
 public:
  /// One scan the pyramid serves: a detector and the options it will scan with.
  struct Use {
    const CascadeDetector* detector = nullptr;
    const DetectOptions* options = nullptr;
  };
  /// Every level the scans in `uses` would make of `grey` (CV_8UC1), each size once, with
  /// the tilted integral where one of them needs it; the levels are made side by side.
  /// Throws std::invalid_argument for a non-grey image or a null use.
  static ImagePyramid Of(const cv::Mat& grey, const std::vector<Use>& uses);

  /// The level of `size`, or nullptr when none was made.
  const IntegralImages* Level(cv::Size size) const;
  cv::Size image_size() const { return image_; }
  size_t levels() const { return levels_.size(); }

 private:
  cv::Size image_;
  std::vector<std::pair<cv::Size, IntegralImages>> levels_;  // by (width, height)
};

/// Detects a cascade's objects at all scales. Immutable after construction, so one detector
/// may serve several threads; the result does not depend on the number of threads.
class CascadeDetector {
 public:
  /// Throws CascadeError when `model` is invalid (CascadeModel::Validate).
  explicit CascadeDetector(const CascadeModel& model);

  /// The objects in `grey` (CV_8UC1; empty gives none), sorted by (x, y, width, height).
  /// `neighbors`, when given, receives each rectangle's cluster size (1 for each window when
  /// min_neighbors is 0). Throws std::invalid_argument on bad options or a non-grey image.
  std::vector<cv::Rect> Detect(const cv::Mat& grey, const DetectOptions& options,
                               std::vector<int>* neighbors = nullptr) const;

  /// The same detections with their scores, in the same order; `stats` (optional) receives
  /// the window counts. `mask` (optional) drops windows before the cascade; throws
  /// std::invalid_argument when it was not made from an image of this size or its shares
  /// are out of range.
  /// `edge_integral` (optional) is EdgeIntegral(grey, options.edges), and `pyramid`
  /// (optional) ImagePyramid::Of(grey, ...) with this scan among its uses, each computed
  /// once by a caller that scans one image with several cascades; a level the pyramid lacks
  /// is made here. Throws std::invalid_argument when the pyramid is of another image size.
  std::vector<Detection> DetectScored(const cv::Mat& grey, const DetectOptions& options,
                                      DetectStats* stats = nullptr,
                                      const WindowMask* mask = nullptr,
                                      const cv::Mat* edge_integral = nullptr,
                                      const ImagePyramid* pyramid = nullptr) const;

  /// The integral (CV_32S, one row and column larger than `grey`) of the Canny edge map
  /// (edges counted 1) that edge pruning counts windows' edges in.
  static cv::Mat EdgeIntegral(const cv::Mat& grey, const EdgePruning& edges);

  /// The detections of the cascade cut to its first k stages, for every k in
  /// 1..stage_count(): element k − 1 equals DetectScored of that k-stage cascade (one scan
  /// serves them all). For ROC curves.
  std::vector<std::vector<Detection>> DetectByStages(const cv::Mat& grey,
                                                     const DetectOptions& options) const;

  const CascadeEvaluator& evaluator() const { return evaluator_; }

 private:
  struct Scan;
  Scan Run(const cv::Mat& grey, const DetectOptions& options, bool all_stages,
           const WindowMask* mask = nullptr, const cv::Mat* edge_integral = nullptr,
           const ImagePyramid* pyramid = nullptr) const;
  std::vector<Detection> Group(const cv::Mat& grey, const DetectOptions& options,
                               const std::vector<cv::Rect>& boxes,
                               const std::vector<double>& weights) const;
  CascadeEvaluator evaluator_;
};

namespace internal {

/// The middle `centre` share of each side of `box`, centred (at least 1 × 1), unclipped.
cv::Rect CentralPart(const cv::Rect& box, double centre);

/// The pyramid scales OpenCV 4.6 scans for an image of `image` pixels and a model window of
/// `window` pixels, as floats (OpenCV keeps them so; every size derived from them is
/// rounded from float arithmetic). Empty when the window does not fit in the image.
std::vector<float> DetectionScales(cv::Size image, cv::Size window, const DetectOptions& options);

/// The size of the pyramid level of scale `s` (OpenCV's rounding of int / float).
cv::Size LevelSize(cv::Size image, float s);
/// The integral images of `grey` resized to `size`, as the detector scans them.
IntegralImages PyramidLevel(const cv::Mat& grey, cv::Size size, bool tilted);

/// cv::groupRectangles(rects, weights, group_threshold, eps) of OpenCV 4.6: clusters of
/// similar rectangles averaged, clusters with <= group_threshold members dropped, and so are
/// small clusters inside larger ones. With group_threshold <= 0 the rectangles are returned
/// unchanged with weight 1. `weights` receives the cluster sizes. Order: by cluster, in
/// order of first member.
/// `level_weights`, when given (one per rectangle), makes it OpenCV's variant with level
/// weights: `out_level_weights` receives each kept cluster's largest member weight.
std::vector<cv::Rect> GroupRectangles(const std::vector<cv::Rect>& rects, int group_threshold,
                                      double eps, std::vector<int>* weights,
                                      const std::vector<double>* level_weights = nullptr,
                                      std::vector<double>* out_level_weights = nullptr);

}  // namespace internal
}  // namespace mjr::sensor
