#pragma once
// Makes one labelled image of a job from a built scene: re-randomises lights and colours,
// draws viewpoints until one gives what the job needs (a positive with a sample of its
// class that passes the filters, or a negative with no visible object of its class), and
// returns the image with its record.

#include <opencv2/core.hpp>

#include <memory>
#include <stdexcept>

#include "sim/labels.h"
#include "sim/renderer.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/image_record.h"
#include "training/dataset/job_plan.h"
#include "training/dataset/scene_randomiser.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {

/// A scene offers no viewpoint that gives what a job needs (or no object of its class).
class NoViewpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Renders and labels the images of one scene. Needs a current GL context (EglContext).
class ImageMaker {
 public:
  /// `scene` must outlive this object; its model's lights and colours are modified.
  ImageMaker(const DatasetConfig& cfg, SceneInstance* scene, uint64_t run_seed);

  /// An image and its record.
  struct Made {
    ImageRecord record;
    cv::Mat bgr;              ///< CV_8UC3, B, G, R (as written to PNG)
    int renders = 0;          ///< frames rendered and labelled to get it (diagnostics)
    int fallback_scenes = 0;  ///< fallback scenes built to get it (diagnostics)
  };

  /// Running totals over every Make() call of this maker, for benchmarks.
  struct Counters {
    long views = 0;           ///< viewpoints drawn
    long views_rejected = 0;  ///< rejected before rendering
    long renders = 0;         ///< id passes rendered
    long quick_rejected = 0;  ///< rejected on the id image alone
    long label_rejected = 0;  ///< rejected after labelling
    long id_pixels = 0;       ///< pixels of the id passes' regions
    /// Wall time per phase, seconds: lights and targets, viewpoint sampling, id passes,
    /// labels and filters, masks and record, the RGB image.
    enum Phase { kSetup, kSampling, kIds, kLabels, kRecord, kRgb, kPhases };
    double seconds[kPhases] = {};
  };
  const Counters& counters() const { return counters_; }

  /// Makes the image of `job` (which must belong to this scene's world). Depends only on
  /// the run seed, the scene and the job number. Throws NoViewpointError naming the
  /// world, seed and class when no viewpoint works within max_attempts.
  Made Make(const Job& job);

  Renderer& renderer() { return *renderer_; }
  const Labeller& labeller() const { return *labeller_; }

 private:
  const DatasetConfig& cfg_;
  SceneInstance* scene_;
  uint64_t run_seed_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Labeller> labeller_;
  SceneRandomiser randomiser_;
  Counters counters_;
};

/// Makes `job`'s image with `maker` (built on the job's batch scene). When that scene has
/// no usable viewpoint (e.g. every victim lies down and the job wants a frontal face), the
/// job's world is rebuilt from fallback seeds drawn from Rng::Derive(run_seed, "fallback",
/// job) — up to kFallbackScenes of them — so the result still depends only on the job.
/// Throws NoViewpointError when all fail.
ImageMaker::Made MakeImageWithFallback(const DatasetConfig& cfg, const SceneSource& source,
                                       uint64_t run_seed, const Job& job, ImageMaker& maker);

/// Fallback scenes tried per job by MakeImageWithFallback.
inline constexpr int kFallbackScenes = 6;

/// The visible mask (CV_8UC1, 0/1) of object `o` of a frame: its instance's pixels, or
/// the pixels of its part's geoms.
cv::Mat VisibleMask(const ObjectLabel& o, const FrameLabels& labels, const Frame& frame,
                    const LabelIndex& index);

}  // namespace mjr::training
