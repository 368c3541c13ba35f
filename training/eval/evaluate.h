#pragma once
// `mjrescue eval`: scores cascades on a dataset made by `mjrescue generate`. The dataset's
// records give the truth of each image made for the class: its counted boxes (samples that
// passed the class's filters) and its ignore boxes (the rest of the class's family in view).
// Each cascade's detections are matched as training/eval/metrics.h says. Its ROC by depth
// comes from one more scan per image that gives the windows accepted by its first k stages
// for every k, scored at the level of windows (before grouping): with k stages a counted box
// is found when an accepted window overlaps it (IoU >= min_iou), and a window overlapping no
// counted or ignore box is false; fppi is false windows per image, false_share their share
// of the windows. Fewer stages accept a superset of windows, so the curve is monotone.

#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sensor/cascade_detector.h"
#include "sensor/skin.h"
#include "training/eval/report.h"

namespace mjr::training {

/// One cascade to score. A path ending in ":mirror" runs the cascade on the mirrored image
/// and mirrors its boxes back (a left-profile cascade used for right profiles).
struct EvalCascade {
  std::string spec;  ///< as given: "file.xml" or "file.xml:mirror"
  std::filesystem::path file;
  bool mirror = false;
  std::string name;  ///< report name: the file's stem, "_mirror" appended when mirrored

  /// Parses a spec. Throws std::invalid_argument naming it when the file does not exist.
  static EvalCascade Parse(const std::string& spec);
};

/// What to score.
struct EvalRequest {
  std::filesystem::path data;  ///< a dataset folder (records/, images/)
  std::string cls;             ///< a ClassTable() class
  std::vector<EvalCascade> cascades;
  sensor::DetectOptions detect;
  /// The colour check (sensor/skin.h), applied as the vision sensor applies it when it is
  /// on and covers `cls`: its prefilter on the windows, then detections whose box centre is
  /// not skin-coloured dropped. The ROC by depth stays the cascade's own (no check).
  sensor::SkinGate skin;
  double min_iou = 0.5;
  bool roc = true;      ///< the first-k-stages curve (one more scan per image)
  int sheet_tiles = 24; ///< contact sheet: half worst misses, half highest-scored false ones
  /// Score only this many of the class's images, evenly spaced in record order (image k of
  /// n is the floor(k * total / n)-th), so that a subset keeps the set's mix of positive and
  /// negative images and of worlds; 0 scores them all.
  int max_images = 0;
};

/// One cascade's result: the report and its contact sheet.
struct EvalResult {
  CascadeReport report;
  cv::Mat contact_sheet;
};

/// Loads the truth of the request's class from `data`'s records. Throws std::runtime_error
/// with one line for an unknown class (naming the known ones), a folder that is not a
/// dataset, or a dataset with no image made for the class. `max_images` > 0 keeps that many,
/// evenly spaced (EvalRequest::max_images); a negative value throws std::invalid_argument.
std::vector<ImageResult> LoadTruth(const std::filesystem::path& data, const std::string& cls,
                                   std::vector<std::string>* image_files, int max_images = 0);

/// Scores every cascade. `progress` (optional) is called after each image of each cascade
/// with (cascade index, images done, images in all).
std::vector<EvalResult> Evaluate(const EvalRequest& request,
                                 const std::function<void(int, int, int)>& progress = {});

/// Robustness to image corruptions (sensor/corruption.h), as Michaelis et al. measure it
/// for detectors (COCO-C): every cascade scored on every image corrupted by each
/// corruption at each severity, the mean of AP50 over them (mPC) and its ratio to the clean
/// AP50 (rPC). Image i of corruption c at severity s is corrupted from the stream
/// Rng::Derive(seed, "eval/<c>/<s>", i), so a report is reproducible to the byte.
struct RobustnessRequest {
  EvalRequest eval;                      ///< data, class, cascades, detection, skin check
  std::vector<std::string> corruptions;  ///< sensor::CorruptionNames(), none that needs depth
  std::vector<int> severities = {1, 2, 3, 4, 5};
  uint64_t seed = 1;
};

/// mPC and rPC from the cells and the clean AP50: the mean of the cells' AP50 and its
/// ratio to the clean one (0 when that is 0).
std::pair<double, double> PerformanceUnderCorruption(const std::vector<RobustnessCell>& cells,
                                                     double clean_ap50);

/// The evaluation set for robustness figures that compare with the literature: the ten
/// corruptions of ImageNet-C's benchmark set that we implement (Gaussian, shot and impulse
/// noise, defocus and motion blur, JPEG, contrast, brightness, pixelate, fog), in the order
/// of sensor::CorruptionNames(). Not in it: ImageNet-C's held-out "extra" ones (speckle
/// noise, Gaussian blur) and our own (depth haze and the dust models), which are the ones to
/// train with, so that training and evaluation corruptions stay disjoint.
const std::vector<std::string>& BenchmarkCorruptions();

/// Throws std::invalid_argument naming an unknown corruption, one that needs depth
/// (datasets hold no depth image), no corruption, or a severity outside 1..5.
void CheckRobustnessRequest(const RobustnessRequest& request);

/// Scores the request (checked as above first).
std::vector<RobustnessReport> EvaluateRobustness(
    const RobustnessRequest& request, const std::function<void(long, long)>& progress = {});

/// The one-line summary table (Markdown) of several results, as `mjrescue eval` prints.
std::string SummaryTable(const std::vector<EvalResult>& results);

}  // namespace mjr::training
