#pragma once
// Our evaluator of a CascadeModel: accepts exactly the windows that OpenCV 4.6's
// cv::CascadeClassifier accepts at one scale, with its arithmetic (32-bit integral images,
// float feature sums scaled by a float-rounded 1/(A·σ), double stage sums, thresholds
// loaded as float minus 1e-5) and its gate that rejects Haar windows with σ ≤ 10 grey
// levels. The trainer mines hard negatives with it; the vision sensor detects with it.

#include <opencv2/core.hpp>

#include <vector>

#include "sensor/cascade.h"

namespace mjr::sensor {

/// The integral images of one 8-bit grey image, as OpenCV's evaluators compute them:
/// (rows + 1) × (cols + 1), 32-bit; `tilted` (the 45° rotated sum) only when asked.
struct IntegralImages {
  cv::Mat sum, sqsum, tilted;  ///< CV_32S

  /// Computes them for `grey` (CV_8UC1).
  static IntegralImages Of(const cv::Mat& grey, bool with_tilted);
  int width() const { return sum.cols - 1; }   ///< of the image
  int height() const { return sum.rows - 1; }  ///< of the image
  /// Sum of pixels of the upright rectangle (x, y, w, h).
  int RectSum(int x, int y, int w, int h) const;
  /// Sum of pixels of the 45° rectangle with corners (x, y), (x − h, y + h), (x + w, y + w),
  /// (x + w − h, y + w + h) (OpenCV's tilted convention).
  int TiltedSum(int x, int y, int w, int h) const;
};

class WindowScanner;

/// Evaluates windows of a model. Cheap to copy; keeps its own copy of the model's trees in
/// the order they are evaluated.
class CascadeEvaluator {
 public:
  explicit CascadeEvaluator(const CascadeModel& model);

  /// Number of stages the window at (x, y) of `ii` (window size = the model's) passes:
  /// stage_count() when accepted; −1 when the window does not fit in the image or, for Haar,
  /// fails the variance gate (σ ≤ 10 grey levels inside the 1-pixel-inset norm rectangle).
  int StagesPassed(const IntegralImages& ii, int x, int y) const;
  bool Accepts(const IntegralImages& ii, int x, int y) const {
    return StagesPassed(ii, x, y) == stage_count();
  }

  /// OpenCV's 1/(A·σ) of the window (rounded to float as OpenCV does), 0 when σ = 0.
  double InverseNorm(const IntegralImages& ii, int x, int y) const;
  /// Haar feature `f` at window (x, y), normalised as OpenCV does: the float product of
  /// HaarSum and the float InverseNorm.
  double HaarValue(const IntegralImages& ii, int f, int x, int y, double inverse_norm) const;
  /// Unnormalised Haar feature sum (float arithmetic, as OpenCV).
  float HaarSum(const IntegralImages& ii, int f, int x, int y) const;
  /// LBP code (0..255) of feature `f` at window (x, y).
  int LbpCode(const IntegralImages& ii, int f, int x, int y) const;

  int stage_count() const { return static_cast<int>(stages_.size()); }
  /// True when a feature the stages use is tilted: images need IntegralImages::Of(…, true).
  bool needs_tilted() const { return needs_tilted_; }
  const CascadeModel& model() const { return model_; }

 private:
  friend class WindowScanner;
  struct Node {
    int left, right, feature;
    float threshold;
    std::array<int, 8> subset;
  };
  struct Tree {
    int first_node;
    int first_leaf;
  };
  struct Stage {
    float threshold;  // file value − 1e-5, as float
    int first_tree, trees;
  };
  CascadeModel model_;
  std::vector<Node> nodes_;
  std::vector<float> leaves_;
  std::vector<Tree> trees_;
  std::vector<Stage> stages_;
  bool needs_tilted_ = false;
};

/// A CascadeEvaluator bound to the integral images of one image: the corners of every
/// feature its trees use are resolved to offsets for the image's row stride once, so a window
/// costs only the reads of the features its stages reach. StagesPassed(x, y) equals
/// CascadeEvaluator::StagesPassed(ii, x, y) for every window; this is the scan loop's form.
/// Holds pointers into `cascade` and `ii`, which must outlive it.
class WindowScanner {
 public:
  WindowScanner(const CascadeEvaluator& cascade, const IntegralImages& ii);
  int StagesPassed(int x, int y) const;
  /// The same, writing the sum of every stage evaluated (the passed ones and the one that
  /// rejected the window) to stage_sums[0..], which must hold stage_count() values; nothing
  /// is written for a window that does not fit or fails the variance gate. The last stage's
  /// sum of an accepted window is OpenCV's level weight (detectMultiScale3).
  int StagesPassed(int x, int y, double* stage_sums) const;
  bool Accepts(int x, int y) const { return StagesPassed(x, y) == stage_count_; }
  int stage_count() const { return stage_count_; }

 private:
  template <bool kSums>
  int Scan(int x, int y, double* sums) const;
  struct HaarNode {
    const int* base;  // sum or tilted
    int ofs[3][4];
    // A third rectangle OpenCV does not read (absent, or of negative weight) gets weight 0
    // and the first one's corners: adding 0 · sum leaves the value's bits as they were, and
    // the loop has no branch on the rectangle count.
    float weight[3];
    float threshold;
    int left, right;
    float leaf[2];  // a stump's leaves: [value < threshold, value >= threshold]
  };
  // Per tree of the cascade: its first node and leaf, and whether it is a stump (one node,
  // both children leaves), evaluated without a data-dependent branch.
  struct ScanTree {
    int first_node, first_leaf;
    bool stump;
  };
  std::vector<ScanTree> trees_;
  struct LbpNode {
    int ofs[16];  // the 4 × 4 grid corners of the 3 × 3 blocks
    const int* subset;
    int left, right;
    float leaf[2];  // a stump's leaves: [code in the subset, not in it]
  };
  const CascadeEvaluator& cascade_;
  const int* sum_;
  const int* sqsum_;
  int cols_, rows_, step_;  // of the integral images
  int norm_[4];             // corners of the 1-pixel-inset norm rectangle
  double norm_area_;
  double reject_below_;  // nf below it: σ ≤ 10 for certain
  int stage_count_;
  std::vector<HaarNode> haar_;
  std::vector<LbpNode> lbp_;
};

}  // namespace mjr::sensor
