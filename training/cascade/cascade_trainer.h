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
#include <map>
#include <string>
#include <vector>

#include "sensor/cascade.h"
#include "sensor/cascade_evaluator.h"
#include "training/cascade/features.h"
#include "training/cascade/stage_trainer.h"

namespace mjr::training {

/// Windows of grey images, swept in a fixed order of units. Unit u < passes() · images is
/// background image u % images in pass u / images: the image at scales from "the whole
/// image is one window" up to full resolution in steps of √2, windows stepping by half their
/// size from the pass's offset (dx, dy) in [0, W/2) × [0, H/2), so no two passes share a
/// window. Once the passes are used, and when a renderer is set, unit passes() · images + k
/// is rendered frame k, scanned at every position in kFrameViews views: the frame and its
/// mirror image, each on four √2 scale chains started 2^(c/8) apart (c = 0..3; only chain 0
/// reaches full resolution), so that one render yields more than six times a frame's
/// windows, none twice. Deterministic: what Mine returns depends only on the position, never on
/// threads or chunking.
class NegativeSource {
 public:
  static constexpr int kFrameViews = 8;

  /// `images`: CV_8UC1, each at least one window in size.
  NegativeSource(std::vector<cv::Mat> images, int width, int height);

  /// A box of a background image (pixels of the image, at any scale: a window at scale s
  /// covers its rectangle divided by s) around which windows are skipped: those that overlap
  /// it at all when min_iou is 0, else those whose intersection over union with it is at
  /// least min_iou (so that windows on parts of the object, below min_iou, are mined).
  struct Excluded {
    cv::Rect box;
    double min_iou = 0;
  };

  /// Windows of background image i near one of boxes[i] (Excluded) are skipped: neither
  /// scanned nor counted. This lets images that show the class serve as negatives outside
  /// its instances. `boxes` has one entry per image (empty: none skipped). Throws
  /// std::invalid_argument when the sizes differ or a min_iou is outside [0, 1].
  void SetExclusions(std::vector<std::vector<Excluded>> boxes);

  /// Frames rendered on demand after the backgrounds: render(k) gives frame k (CV_8UC1, at
  /// least one window), the same k always the same frame. Called from one thread at a time.
  void SetRenderer(std::function<cv::Mat(long)> render) { render_ = std::move(render); }

  /// Appends to `out` the windows (width × height) that `cascade` accepts, in sweep order,
  /// until `out` holds `n`, `max_windows` windows were scanned (checked between units), or
  /// the sweep is used up. Scans on `threads` threads; `progress(scanned, found)` (may be
  /// empty) is called now and then from this thread. Returns the number of windows the
  /// sweep needed: those of the units consumed, the last one only up to the n-th accepted
  /// window when it completes n (the acceptance ratio is n over this, as traincascade's).
  /// The next call starts at the next unit either way. exhausted() tells whether the sweep
  /// ended.
  long Mine(const sensor::CascadeEvaluator& cascade, int n, int threads, long max_windows,
            std::vector<cv::Mat>* out, const std::function<void(long, int)>& progress = {});
  bool exhausted() const { return !render_ && next_ >= background_units(); }
  /// The next unit of the sweep (for resuming).
  long position() const { return next_; }
  /// Continues a sweep from position(). Throws std::invalid_argument when out of range.
  void Seek(long position);
  int passes() const { return (width_ / 2) * (height_ / 2); }  ///< distinct offsets
  long background_units() const { return static_cast<long>(passes()) * images_.size(); }
  /// Frames rendered so far in the sweep (0 before the backgrounds are used up).
  long frames_used() const { return std::max(0L, next_ - background_units()); }

 private:
  struct Unit {
    std::vector<cv::Mat> accepted;
    std::vector<long> accepted_at;  // windows of the unit scanned up to each accepted one
    long scanned = 0;
  };
  // Scans `img` at the scales first · phase · √2^k below 1 (and at 1 when
  // `full_resolution`), first making the whole image one window; slots[p] (null: skip) gets
  // pass p's windows and count, each unit's in (scale, y, x) order. Windows near one of
  // `exclude` (image pixels; may be null) are skipped.
  void Scan(const sensor::CascadeEvaluator& cascade, const cv::Mat& img, double phase,
            bool full_resolution, const std::vector<Unit*>& slots,
            const std::vector<Excluded>* exclude = nullptr) const;
  // A rendered frame's kFrameViews views, every offset of each, into one unit.
  void ScanFrame(const sensor::CascadeEvaluator& cascade, const cv::Mat& frame, Unit* unit) const;
  std::vector<cv::Mat> images_;
  std::vector<std::vector<Excluded>> exclusions_;  // empty, or one list per image
  int width_, height_;
  long next_ = 0;
  std::function<cv::Mat(long)> render_;
  std::map<long, cv::Mat> spare_frames_;  // rendered, not yet consumed: frame number → frame
  // Measured on the last chunk, only to size the next one.
  double windows_per_unit_ = 0, acceptance_ = 0;
  long last_units_ = 0;
};

/// Options of the whole cascade, with opencv_traincascade's defaults where it has them.
struct CascadeTrainOptions {
  int width = 20, height = 20;  ///< window, pixels
  sensor::CascadeFeatureType type = sensor::CascadeFeatureType::kHaar;
  HaarMode mode = HaarMode::kBasic;  ///< Haar only
  bool symmetric = false;            ///< features of the left half only (GenerateFeaturePool)
  int num_pos = 2000;                ///< positives per stage
  int num_neg = 1000;                ///< negatives per stage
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
  /// The mining that ended training by acceptance ratio (its stage was not trained).
  StageReport final_mining;
  /// True when training ended normally (the stage count or the acceptance ratio).
  bool complete() const { return stop == Stop::kStages || stop == Stop::kAcceptance; }
};

/// Called during mining for stage `stage`: windows scanned and negatives found so far.
using MiningProgress = std::function<void(int stage, long scanned, int found)>;

/// Trains from a pool of positive windows (width × height, CV_8UC1) and a negative source,
/// after the `done` stages of an earlier run (whose sweep `negatives` continues; node
/// features index GenerateFeaturePool(type, width, height, mode, symmetric)). `on_stage` is called
/// after each new stage (for progress lines and saving). Throws std::invalid_argument / OptionError
/// on bad options.
CascadeTrainResult TrainCascade(const std::vector<cv::Mat>& positive_pool,
                                NegativeSource& negatives, const CascadeTrainOptions& options,
                                const std::function<void(const CascadeTrainResult&)>& on_stage = {},
                                const std::vector<sensor::CascadeStage>& done = {},
                                const MiningProgress& on_mining = {});

}  // namespace mjr::training
