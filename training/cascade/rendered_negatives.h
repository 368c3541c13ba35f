#pragma once
// Negative frames rendered on demand for the cascade trainer. At late stages a cascade
// accepts about 1e-6 of background windows, so hard-negative mining needs billions of
// windows: more than a folder of images holds. RenderedNegatives renders as many fresh
// negatives of one class as asked for, from the train worlds of a dataset written by
// `mjrescue generate`, through the generator's own negative path (free viewpoints, the
// ray pre-check, the geom-id quick check and the label filter: no visible pixel of
// anything the class is made of), only under a seed of its own.
//
// The dataset folder's job.json holds the configuration and seed it was generated with,
// which is all this needs, except for worlds given as MJCF files by a path relative to the
// configuration's folder: job.json keeps the name as written, so that folder must be
// given (RenderedNegativesOptions::world_dir). Procedural worlds need nothing more.
//
// Frames are grouped like the generator's jobs: frames [b·n, (b+1)·n) (n = frames per
// scene) come from one scene built from world worlds[b % #worlds]. Frame k draws from a
// run seed derived from (dataset seed, class, seed), which the dataset's own streams never
// use, and from nothing else, so it does not depend on which frames were asked for before.

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/camera.h"

namespace mjr::training {

/// Options of RenderedNegatives; zeros take the dataset's values.
struct RenderedNegativesOptions {
  /// Frame size, pixels, each in 16..4096; 0 x 0 = the dataset's image size. The
  /// dataset's vertical field of view is kept, so a larger frame of the same aspect sees
  /// the same scene at a finer scale (more windows per render, cheaper per window).
  int width = 0;
  int height = 0;
  /// Frames rendered from one built scene, >= 1; 0 = the dataset's images_per_scene.
  /// More frames per scene amortise the scene build over more frames, at less variety.
  int frames_per_scene = 0;
  /// Folder that the dataset's MJCF world names (*.xml, relative ones) resolve against:
  /// the folder of the configuration it was generated from. Unused by procedural worlds.
  std::filesystem::path world_dir;

  /// Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

/// Where one frame was rendered from (for tests and diagnostics).
struct RenderedNegativeView {
  std::string world;        ///< world name, as in the dataset's configuration
  uint64_t scene_seed = 0;  ///< seed the world was built from (a fallback scene's, if used)
  CameraSpec camera;        ///< free pose (p_WC metres, yaw and pitch degrees) and FOV
  int attempts = 0;         ///< viewpoints drawn in that scene to find it
};

/// Negative frames of class `cls` rendered on demand from the train worlds of a dataset.
///
/// Not thread-safe, and it owns no GL context: an OpenGL context (sim/egl_context.h) must
/// be current on the calling thread for the constructor, every Frame() and the destructor,
/// the same context throughout (the renderer's GPU resources live in it). To render on
/// several threads, give each thread its own instance and context; on llvmpipe this gains
/// little, as one process's contexts share its rasteriser. Non-copyable.
class RenderedNegatives {
 public:
  /// Reads `dataset_dir`/job.json. Throws std::runtime_error naming job.json when it is
  /// missing or unreadable, `cls` when it is no known class or not one of the dataset's
  /// classes (only a configured class is labelled, so only its absence can be checked),
  /// and an MJCF world that cannot be found; std::invalid_argument for bad options.
  RenderedNegatives(const std::filesystem::path& dataset_dir, const std::string& cls, uint64_t seed,
                    const RenderedNegativesOptions& options = {});
  ~RenderedNegatives();
  RenderedNegatives(const RenderedNegatives&) = delete;
  RenderedNegatives& operator=(const RenderedNegatives&) = delete;

  /// Grey (CV_8UC1, COLOR_BGR2GRAY of the rendered image) frame number k, 0 <= k <=
  /// INT_MAX, of frame_size(). Deterministic in (dataset, cls, seed, options, k). Fills
  /// `view` when given. Builds a scene when k's scene is not the last one used, so
  /// ascending k is the cheap order. Throws std::out_of_range for a bad k, and
  /// NoViewpointError (training/dataset/image_maker.h) when neither k's scene nor its
  /// fallback scenes give a negative view.
  cv::Mat Frame(long k, RenderedNegativeView* view = nullptr);

  /// Size of every frame, pixels.
  cv::Size frame_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mjr::training
