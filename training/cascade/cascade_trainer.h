#pragma once
// The stage loop of a Haar cascade (../shared/reference/cascade_format.md, "Stage loop"):
// before each stage, the positives the cascade so far still accepts are read from the start
// of the pool (rejected ones are skipped and replaced, as opencv_traincascade does), and
// negatives are mined: windows of background images that the cascade so far accepts.
// Training stops at the requested number of stages, when the acceptance ratio of the mined
// negatives reaches max_false_alarm^stages, or with a named cause (too few positives,
// negatives exhausted).

#include <opencv2/core.hpp>

#include <functional>
#include <string>
#include <vector>

#include "sensor/cascade.h"
#include "sensor/cascade_evaluator.h"
#include "training/cascade/features.h"
#include "training/cascade/stage_trainer.h"

namespace mjr::training {

/// Windows of grey background images, swept in a fixed order: each image at scales from
/// "the whole image is about one window" up to full resolution in steps of √2, windows
/// stepping by half their size; every further pass starts at a new (dx, dy) offset, so a
/// pass never repeats an earlier one's windows. Deterministic.
class NegativeSource {
 public:
  /// `images`: CV_8UC1, each at least one window in size.
  NegativeSource(std::vector<cv::Mat> images, int width, int height);

  /// Appends to `out` windows (width × height) that `cascade` accepts, until `out` holds `n`
  /// or every pass is used; scans images on `threads` threads and keeps the sweep's order.
  /// Returns the number of windows scanned. exhausted() tells whether the sweep ended.
  long Mine(const sensor::CascadeEvaluator& cascade, int n, int threads, std::vector<cv::Mat>* out);
  bool exhausted() const { return pass_ >= passes(); }
  /// Where the sweep stands: the pass and the next image in it (for resuming).
  std::pair<int, size_t> position() const { return {pass_, next_}; }
  /// Continues a sweep from position(). Throws std::invalid_argument when out of range.
  void Seek(std::pair<int, size_t> position);
  int passes() const { return (width_ / 2) * (height_ / 2); }  ///< distinct offsets

 private:
  // Every window of image i in pass p that `cascade` accepts, in sweep order.
  std::vector<cv::Mat> AcceptedIn(const sensor::CascadeEvaluator& cascade, size_t i, int p,
                                  long* scanned) const;
  std::vector<cv::Mat> images_;
  int width_, height_;
  int pass_ = 0;
  size_t next_ = 0;  // next image of the pass
};

/// Options of the whole cascade, with opencv_traincascade's defaults where it has them.
struct CascadeTrainOptions {
  int width = 20, height = 20;  ///< window, pixels
  HaarMode mode = HaarMode::kBasic;
  int num_pos = 2000;  ///< positives per stage
  int num_neg = 1000;  ///< negatives per stage
  int num_stages = 20;
  StageOptions stage;
};

/// One finished stage.
struct StageReport {
  int index = 0;
  int positives_consumed = 0;   ///< pool entries read for this stage (accepted + rejected)
  long windows_scanned = 0;     ///< negative windows looked at to mine this stage
  double acceptance_ratio = 0;  ///< negatives found / windows scanned
  double seconds_mining = 0;
  StageResult result;
};

/// The outcome: the cascade of the finished stages and why training stopped.
struct CascadeTrainResult {
  sensor::CascadeModel model;
  std::vector<StageReport> stages;
  /// Why training stopped. kStages and kAcceptance are the two normal ends.
  enum class Stop { kStages, kAcceptance, kTooFewPositives, kNegativesExhausted, kStalled };
  Stop stop = Stop::kStages;
  std::string stop_reason;  ///< one line: the cause and, where there is one, the remedy
  /// True when training ended normally (the stage count or the acceptance ratio).
  bool complete() const { return stop == Stop::kStages || stop == Stop::kAcceptance; }
};

/// Trains from a pool of positive windows (width × height, CV_8UC1) and a negative source,
/// after the `done` stages of an earlier run (whose sweep `negatives` continues; node
/// features index GenerateHaarFeatures(width, height, mode)). `on_stage` is called after
/// each new stage (for progress lines and saving). Throws std::invalid_argument /
/// OptionError on bad options.
CascadeTrainResult TrainCascade(const std::vector<cv::Mat>& positive_pool,
                                NegativeSource& negatives, const CascadeTrainOptions& options,
                                const std::function<void(const CascadeTrainResult&)>& on_stage = {},
                                const std::vector<sensor::CascadeStage>& done = {});

}  // namespace mjr::training
