#pragma once
// Scoring a detector against ground truth, the maths of `mjrescue eval`: detections matched
// to truth boxes greedily by score (as COCO does, with COCO's crowd boxes as "ignore"
// boxes), the summary numbers of a test set (recall, false positives per image, AP50), and
// recall broken down by distance, size or a tag (world, lighting). Pure functions of boxes
// and scores: no files, no images, no detector.

#include <opencv2/core.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace mjr::training {

/// One ground-truth box of an image, in pixels of that image.
struct TruthBox {
  cv::Rect box;  ///< pixels, top-left origin
  enum Kind {
    /// A positive the detector must find.
    kCounted,
    /// An instance of the class's family outside the class's filters (a profile head for a
    /// frontal-face cascade, 40 % occluded, too small): a detection on it is neither true
    /// nor false, and one ignore box may absorb any number of detections (COCO iscrowd).
    kIgnore,
    /// A painted face on a poster: a detection on it is false, and counted separately too.
    kPainted,
  } kind = kCounted;
  double distance_m = 0;  ///< distance from the camera to the object, metres
};

/// One detection: a box in pixels and the detector's confidence (higher is surer; any
/// finite value, only the order matters).
struct ScoredBox {
  cv::Rect box;  ///< pixels, top-left origin
  double score = 0;
};

/// What a detection turned out to be.
enum class Outcome { kTrue, kFalse, kIgnored };

/// The matching of one image's detections to its truth boxes (MatchImage).
struct ImageMatch {
  std::vector<Outcome> outcome;  ///< per detection
  /// Per detection: the truth box it matched (kTrue) or the ignore box that absorbed it
  /// (kIgnored); -1 for a false detection.
  std::vector<int> truth_of;
  std::vector<int> matched_by;  ///< per truth box: the detection that matched it, or -1
  /// Per detection: 1 for a false detection with IoU >= min_iou on a kPainted box, else 0.
  std::vector<char> on_painted;
};

/// Intersection over union of two boxes, in [0, 1]; 0 when both are empty.
double IoU(const cv::Rect& a, const cv::Rect& b);

/// Matches the detections of one image to its truth, greedily by score: detections are
/// visited by descending score (ties by ascending detection index). Each takes the
/// unmatched kCounted box with the highest IoU >= min_iou (ties: the lowest truth index)
/// and is true; failing that, it is ignored when its IoU with a kIgnore box is >= min_iou
/// (the one of highest IoU is recorded); otherwise it is false, flagged on_painted when its
/// IoU with a kPainted box is >= min_iou. A second detection on an already matched counted
/// box is therefore false (a duplicate) unless an ignore box absorbs it.
/// Throws std::invalid_argument for min_iou outside (0, 1] or a score that is not finite.
ImageMatch MatchImage(const std::vector<TruthBox>& truth, const std::vector<ScoredBox>& dets,
                      double min_iou = 0.5);

/// One test image: its truth, the detector's output, their matching and the image's tags.
struct ImageResult {
  std::vector<TruthBox> truth;
  std::vector<ScoredBox> dets;
  ImageMatch match;      ///< MatchImage(truth, dets), sized to match them
  std::string world;     ///< world template the image was rendered in ("office", ...)
  std::string lighting;  ///< lighting condition of the image ("day", "dim", ...)
};

/// The numbers of a test set.
struct Summary {
  long images = 0;
  long positives = 0;        ///< kCounted truth boxes
  long true_positives = 0;   ///< detections matched to a counted box
  long false_positives = 0;  ///< detections neither true nor ignored (painted included)
  long ignored = 0;          ///< detections absorbed by an ignore box
  long painted_false = 0;    ///< false detections on a painted face (on_painted)
  double recall = 0;         ///< true_positives / positives; 0 with no positive
  /// false_positives / (true_positives + false_positives); 0 with no counted detection.
  double false_share = 0;
  double fppi = 0;  ///< false positives per image; 0 with no image
  /// true_positives / (true_positives + false_positives); 1 with no counted detection.
  double precision = 1;
  double ap50 = 0;  ///< AveragePrecision101 of all non-ignored detections, in [0, 1]
};

/// Sums a test set's matches (each ImageResult's match must be sized to its dets and
/// truth; InvariantError otherwise). AP50 pools the non-ignored detections of all images
/// in image order, then detection order, and is exact for whatever min_iou the matches
/// used (0.5 for AP50 proper).
Summary Summarise(const std::vector<ImageResult>& results);

/// COCO-style 101-point interpolated average precision of detections given as (score,
/// is_true) against `positives` truth boxes: sorted by descending score (stable), cumulative
/// precision made non-increasing from the right, sampled at recall r = k / 100 for
/// k = 0 … 100 (the precision at the first detection whose cumulative recall is >= r, 0
/// when recall never reaches r), and averaged. 0 when positives is 0.
double AveragePrecision101(std::vector<std::pair<double, bool>> score_is_true, long positives);

/// Recall of the counted truth boxes within one bin of a breakdown.
struct Bin {
  std::string label;      ///< "1.0-2.0 m" for a value bin, the tag itself for a tag bin
  double lo = 0, hi = 0;  ///< value range [lo, hi) in the breakdown's unit; 0, 0 for tags
  long positives = 0;     ///< counted truth boxes in the bin
  long found = 0;         ///< of those, matched by a detection
  double recall = 0;      ///< found / positives; 0 with no positive
};

/// Recall of counted truth boxes binned by `value` (distance, box height, ...) into
/// [edges[i], edges[i + 1]); boxes whose value falls outside every bin (or is NaN) are left
/// out. Labels are "<lo>-<hi> <unit>" with at least one decimal ("1.0-2.0 m", "0.25-0.5 m";
/// no unit when `unit` is empty). Throws std::invalid_argument unless edges has at least two
/// values, finite and strictly increasing.
std::vector<Bin> RecallByValue(const std::vector<ImageResult>& results,
                               const std::vector<double>& edges,
                               const std::function<double(const TruthBox&)>& value,
                               const std::string& unit);

/// Recall of counted truth boxes by a tag of their image (world, lighting): one bin per
/// distinct tag of the images (a tag of images without positives gives a bin with none),
/// sorted by label.
std::vector<Bin> RecallByTag(const std::vector<ImageResult>& results,
                             const std::function<std::string(const ImageResult&)>& tag);

/// The detector cut to its first `stages` stages, scored on the test set.
struct RocPoint {
  int stages = 0;          ///< stages kept, counting from the first
  double recall = 0;       ///< Summary::recall
  double fppi = 0;         ///< Summary::fppi, false positives per image
  double false_share = 0;  ///< Summary::false_share
};

/// True when recall and fppi never grow as stages grow (points taken in order of stages;
/// ties in stages compared in the given order), as a cascade's extra stages can only reject
/// windows. Empty and single-point curves are monotone.
bool RocIsMonotone(const std::vector<RocPoint>& points);

}  // namespace mjr::training
