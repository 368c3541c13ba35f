#pragma once
// `mjrescue train`: a cascade trained into a run folder that holds what opencv_traincascade's
// -data folder holds, so the same command resumes after the last finished stage:
//   params.json        the options (a rerun with other options is refused, naming the first
//                      difference)
//   stageN.json        stage N: its stumps (features as indices of the generated pool) and
//                      the negative sweep's position after its mining
//   cascade.xml        the finished stages in OpenCV's format, rewritten after each stage
// Every file is written atomically, so a kill at any moment leaves a folder that resumes,
// and a resumed run gives the same bytes as an uninterrupted one.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "training/cascade/cascade_trainer.h"

namespace mjr::training {

/// Negatives rendered on demand once the backgrounds are used up (RenderedNegatives).
struct RenderSettings {
  bool enabled = false;
  std::filesystem::path dataset;  ///< the dataset folder (job.json) of mjrescue generate
  std::string cls;
  uint64_t seed = 1;
  /// Frame size, pixels: larger frames give more windows per render, cheaper per window.
  int width = 1024, height = 768;
  int frames_per_scene = 48;        ///< frames rendered from one built scene
  std::filesystem::path world_dir;  ///< folder that relative MJCF world names resolve against
};

/// Positives made from a dataset's images instead of its .vec (needs --data): each positive's
/// training box as in the .vec, then `jitter_copies` crops of it shifted by up to `shift` of
/// its side, scaled by up to `scale` (log-uniform) and turned by up to `rotate_deg`, and with
/// `mirror` each of those
/// mirrored left to right; then shuffled. Seeded: the draws of image k come from
/// Rng::Derive(seed, "jitter", k), the order from Rng::Derive(seed, "jitter_order"). Jitter
/// teaches the cascade the neighbouring windows of an object, which grouping (min_neighbors)
/// needs.
struct PositiveAugment {
  int jitter_copies = 0;  ///< >= 0
  double shift = 0.06;    ///< of the box side, in [0, 0.5]
  double scale = 0.1;     ///< log-uniform in [1 / (1 + scale), 1 + scale]; in [0, 1]
  bool mirror = false;    ///< also each crop mirrored (for classes symmetric left-right)
  /// Each jittered crop also turned in the image plane by up to this many degrees either
  /// way (uniform; about the crop's centre, edges reflected), in [0, 90]; 0 = none. Drawn
  /// only when above 0, so runs without rotation keep their crops.
  double rotate_deg = 0;
  /// Cut each crop as the detector sees it: the whole image scaled bilinearly
  /// (INTER_LINEAR_EXACT, as cv::CascadeClassifier and the mined negatives are) until the
  /// box is the window's size, then the window taken from it. Off: the box alone reduced
  /// with INTER_AREA, which averages away the noise and the aliasing that large objects
  /// show the detector.
  bool detector_view = false;
  uint64_t seed = 1;
  bool enabled() const { return jitter_copies > 0 || mirror || detector_view; }
};

/// A second dataset of mjrescue generate whose images join a dataset's training flipped left
/// to right: a right-profile set read as left profiles, so that one cascade learns the
/// victims of both. Its class `cls` (its records' class, with the same sample size), once
/// mirrored, stands for the request's class. Its positives, its backgrounds and (with
/// negatives_from_positives) its positive images are used as the first dataset's are, all
/// mirrored; rendered negatives come from the first dataset only.
struct MirroredDataset {
  std::filesystem::path dir;  ///< empty: none
  std::string cls;
  bool empty() const { return dir.empty(); }
};

/// What to train from and where to.
struct TrainRequest {
  std::filesystem::path out;  ///< the run folder
  std::filesystem::path vec;  ///< positives: an opencv_createsamples .vec of width × height
  std::filesystem::path bg;   ///< negatives: bg.txt, one image path per line (relative to it)
  CascadeTrainOptions options;
  RenderSettings render;
  PositiveAugment augment;  ///< used with a dataset (render.dataset) only
  /// With a dataset: its positive images of the class join the backgrounds (interleaved
  /// with them: background 0, positive image 0, background 1, ...), mined outside
  /// every labelled instance of the class's family (PositiveImageNegatives). Their bodies,
  /// furniture and clutter around the object are negatives that images without the class
  /// never show.
  bool negatives_from_positives = false;
  /// With negatives_from_positives: 0 skips every window that overlaps an instance; above 0,
  /// around each counted instance of `cls` only the windows whose IoU with its training box
  /// is at least this, so that windows on parts of the object (a plant's crown, a chair's
  /// seat) and half on it are mined, as the scorer counts them false (IoU below 0.5).
  double part_negatives_iou = 0;
  /// With a dataset: a second one, used mirrored (MirroredDataset).
  MirroredDataset mirrored;
};

/// The positive images of class `cls` in the dataset folder `dataset` (grey), and for each
/// the boxes to skip when mining it. With part_iou 0: windows overlapping the tight or the
/// training box of any sample its record lists (counted and ignored instances alike). With
/// part_iou above 0, a counted sample of `cls` skips only the windows whose IoU with its
/// training box is at least part_iou; ignored samples and other classes still skip every
/// overlapping window. With `mirror`, each image and its boxes flipped left to right (a box
/// at x of width w in an image of width W goes to W − x − w). Throws std::runtime_error
/// naming an unreadable image or record, or a class without positive images.
void PositiveImageNegatives(const std::filesystem::path& dataset, const std::string& cls,
                            std::vector<cv::Mat>* images,
                            std::vector<std::vector<NegativeSource::Excluded>>* exclusions,
                            double part_iou = 0, bool mirror = false);

/// The width × height window of grey image `grey` that a detector scanning with window
/// width × height sees for `box`: the whole image scaled by the box's size over the window's
/// (the larger of the two ratios) with cv::INTER_LINEAR_EXACT, as cv::CascadeClassifier
/// scales its pyramid, and the window cut at the box's scaled corner (kept inside the
/// level). A box smaller than the window is enlarged the same way.
cv::Mat DetectorViewSample(const cv::Mat& grey, const cv::Rect& box, int width, int height);

/// The positives of PositiveAugment for class `cls` of the dataset folder `dataset`, each
/// width × height grey. Throws std::runtime_error naming a missing image, a class without
/// positives or a window that is not the class's sample size; std::invalid_argument for
/// values out of range. With a `mirrored` dataset its crops join the pool before the
/// shuffle, each cut from the image flipped left to right (its box flipped with it), its
/// draws from Rng::Derive(seed, "jitter_mirrored", k); without one the pool is as before.
std::vector<cv::Mat> AugmentedPositives(const std::filesystem::path& dataset,
                                        const std::string& cls, const PositiveAugment& a, int width,
                                        int height, const MirroredDataset& mirrored = {});

/// Where a mjrescue generate dataset keeps a class's OpenCV inputs:
/// DIR/opencv/<cls>/<cls>.vec and DIR/opencv/<cls>/bg.txt; also sets the dataset and class
/// that negatives are rendered from (request->render; enabling it is the caller's choice).
/// Throws std::runtime_error naming what is missing.
void UseDataset(const std::filesystem::path& dir, const std::string& cls, TrainRequest* request);

/// The images a bg.txt lists (one path per line, relative to the list's folder unless
/// absolute; blank lines and trailing spaces and carriage returns skipped), grey, each
/// flipped left to right with `mirror`. Throws std::runtime_error naming the list and line:
/// an unreadable list or image, an image smaller than width × height, no image at all.
std::vector<cv::Mat> ReadBackgroundList(const std::filesystem::path& bg, int width, int height,
                                        bool mirror = false);

/// Trains (resuming from `out`), printing one line per stage to `progress` (may be null).
/// Throws std::runtime_error (bad inputs, a run folder of other options), OutputError.
CascadeTrainResult RunTraining(const TrainRequest& request, std::FILE* progress);

}  // namespace mjr::training
