#pragma once
// Boosting one stage of a Haar or LBP cascade as opencv_traincascade does (../shared/
// reference/cascade_format.md, "Boosting one stage"): weights 1/N; each round a tree of
// max_depth levels grown greedily on the samples that survive weight trimming, a weight
// update by boosting type (Gentle, Real, Discrete or Logit AdaBoost), and the stage
// threshold that keeps min_hit_rate of the positives; rounds stop when the stage's
// false-alarm rate on the negatives is at most max_false_alarm.
//
// Speed: every sample's feature values are quantised once per stage, one byte each (Haar:
// 256 equal bins between the feature's minimum and maximum; LBP: the 8-bit code itself),
// for as many features as precalc_mb holds; the rest are quantised again whenever a tree
// level needs them. A tree level is then one pass of weighted histograms over the pool,
// split across threads. A Haar split's threshold is set between the exact values on either
// side, so the tree OpenCV evaluates sends every training sample where the histogram did.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sensor/cascade.h"

namespace mjr::training {

/// opencv_traincascade's -bt: Discrete, Real, Logit and Gentle AdaBoost.
enum class BoostType { kDiscrete, kReal, kLogit, kGentle };

/// "DAB", "RAB", "LB", "GAB".
const char* BoostTypeName(BoostType type);
/// Parses a boosting type name (case-sensitive, as traincascade's -bt). Throws
/// std::invalid_argument naming the value.
BoostType ParseBoostType(const std::string& name);

/// Options of one stage, with opencv_traincascade's defaults.
struct StageOptions {
  BoostType boost = BoostType::kGentle;
  double min_hit_rate = 0.995;     ///< fraction of positives the stage must keep, (0, 1]
  double max_false_alarm = 0.5;    ///< target fraction of negatives passing, (0, 1)
  double weight_trim_rate = 0.95;  ///< weight mass kept for finding splits, (0, 1]; 1 = off
  int max_depth = 1;               ///< levels of splits per tree, 1..8; 1 = stumps
  int max_weak_count = 100;        ///< trees at most, >= 1
  /// Rounds without a new lowest false-alarm rate after which the stage gives up as
  /// stalled (negatives that look like the positives), >= 1.
  int stall_rounds = 25;
  /// Memory for the cached quantised feature values (one byte per feature and sample), MB,
  /// >= 1. Features beyond it are quantised again at every tree level, which is slower but
  /// gives the same stage.
  int precalc_mb = 1024;
  int threads = 0;  ///< 0 = all cores

  /// Throws OptionError naming the first bad value.
  void Validate() const;
};

/// What a stage did on its training set.
struct StageResult {
  sensor::CascadeStage stage;
  double hit_rate = 0;     ///< positives passing the stage
  double false_alarm = 0;  ///< negatives passing the stage
  bool stalled = false;    ///< stall_rounds passed without lowering the false-alarm rate
  /// Every training sample's stage sum (positives first) as the trainer computed it.
  /// CascadeEvaluator computes the same numbers and passes a sample when its sum is
  /// >= float(threshold) − 1e-5 (Haar windows it rejects for σ <= 10 aside).
  std::vector<double> sums;
  int precalculated_features = 0;  ///< features whose quantised values were cached
  double seconds_features = 0, seconds_boosting = 0;
  /// Feature values computed for the split search, samples × features: cached features
  /// once, the others at every tree level.
  long feature_evaluations = 0;
};

/// Trains one stage on W×H grey windows (CV_8UC1, of the window size of `features`).
/// `features` gives the feature type, window size and pool (haar or lbp; its stages are
/// ignored); node feature indices in the result refer to that pool. The pool, positives and
/// negatives must be non-empty. Throws OptionError for bad options, std::invalid_argument
/// for bad input and sensor::CascadeError for a feature that leaves the window.
StageResult TrainStage(const sensor::CascadeModel& features, const std::vector<cv::Mat>& positives,
                       const std::vector<cv::Mat>& negatives, const StageOptions& options);

/// TrainStage with the Haar feature pool `pool` of a width × height window.
StageResult TrainHaarStage(const std::vector<sensor::HaarFeature>& pool, int width, int height,
                           const std::vector<cv::Mat>& positives,
                           const std::vector<cv::Mat>& negatives, const StageOptions& options);

namespace internal {

/// The feature values of a set of same-size grey windows. The windows' integral images are
/// stored position-major (for each integral position, every window's value in a row), so one
/// table of corner positions per feature serves every window and a feature's values for all
/// windows are a few row-wise integer sums. The arithmetic is CascadeEvaluator's: values
/// equal CascadeEvaluator::HaarValue and LbpCode bit for bit.
class WindowFeatures {
 public:
  /// `features` gives the type, window size and pool (its stages are ignored). Throws
  /// std::invalid_argument when a window is not a CV_8UC1 image of the window size and
  /// sensor::CascadeError when a feature leaves the window.
  WindowFeatures(const sensor::CascadeModel& features, const std::vector<cv::Mat>& windows);

  int feature_count() const { return features_; }
  int window_count() const { return n_; }
  bool haar() const { return haar_; }

  /// Haar feature `f`'s normalised value in every window: out[window_count()].
  void HaarValues(int f, float* out) const;
  /// LBP feature `f`'s code in every window: out[window_count()].
  void LbpCodes(int f, uint8_t* out) const;
  /// Feature `f` quantised in every window: Haar values in 256 equal bins between their
  /// minimum and maximum (bins grow with the value); LBP codes as they are. `scratch` holds
  /// window_count() floats.
  void Quantise(int f, float* scratch, uint8_t* out) const;

 private:
  // Integral positions (row · (W + 1) + column) of a feature's corners.
  struct HaarCorners {
    int corner[3][4];  // per rectangle: the corners added, subtracted, subtracted, added
    float weight[3];
    int rects;
    bool tilted;
  };
  struct LbpCorners {
    int grid[4][4];  // the 4 × 4 block corners, [row][column]
  };
  const int32_t* Row(const std::vector<int32_t>& table, int position) const {
    return table.data() + static_cast<size_t>(position) * n_;
  }

  bool haar_;
  int n_, features_;
  std::vector<int32_t> sum_, tilted_;  // [integral position][window]
  std::vector<float> inverse_norm_;    // per window
  std::vector<HaarCorners> haar_corners_;
  std::vector<LbpCorners> lbp_corners_;
};

}  // namespace internal
}  // namespace mjr::training
