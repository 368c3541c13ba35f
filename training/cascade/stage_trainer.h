#pragma once
// Boosting one stage of a Haar cascade with Gentle AdaBoost stumps (../shared/reference/
// cascade_format.md, "Boosting one stage"): weights 1/N, each round the regression stump
// of least weighted squared error over the whole feature pool, w *= exp(−y f(x)), weight
// trimming, and the stage threshold that keeps min_hit_rate of the positives; rounds stop
// when the stage's false-alarm rate on the negatives is at most max_false_alarm.
//
// Speed: every sample's feature values are quantised once per stage into 256 bins per
// feature (one byte each), so a round is one pass of weighted histograms over the pool,
// split across threads; the chosen split's threshold is then set between the exact values
// on either side, so the stump OpenCV evaluates sends every training sample where the
// histogram did.

#include <opencv2/core.hpp>

#include <vector>

#include "sensor/cascade.h"

namespace mjr::training {

/// Options of one stage, with opencv_traincascade's defaults.
struct StageOptions {
  double min_hit_rate = 0.995;     ///< fraction of positives the stage must keep, (0, 1]
  double max_false_alarm = 0.5;    ///< target fraction of negatives passing, (0, 1)
  double weight_trim_rate = 0.95;  ///< weight mass kept for finding splits, (0, 1]; 1 = off
  int max_weak_count = 100;        ///< stumps at most, >= 1
  /// Rounds without a new lowest false-alarm rate after which the stage gives up as
  /// stalled (negatives that look like the positives), >= 1.
  int stall_rounds = 25;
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
  double seconds_features = 0, seconds_boosting = 0;
  long feature_evaluations = 0;
};

/// Trains one stage on W×H grey windows (CV_8UC1, all of the pool's window size). Feature
/// indices in the result refer to `pool`. Positives and negatives must both be non-empty.
/// Throws std::invalid_argument.
StageResult TrainHaarStage(const std::vector<sensor::HaarFeature>& pool, int width, int height,
                           const std::vector<cv::Mat>& positives,
                           const std::vector<cv::Mat>& negatives, const StageOptions& options);

}  // namespace mjr::training
