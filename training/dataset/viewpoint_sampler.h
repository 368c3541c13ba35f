#pragma once
// Camera viewpoints where a robot could be: on free floor, at camera heights in the
// configured range, aimed (with jitter) at a target object from a distance that gives it
// a wanted size in pixels, or (for negatives) looking in a random direction.

#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "sim/camera.h"
#include "sim/labels.h"
#include "training/dataset/classes.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {

/// An object a positive view can be aimed at.
struct Target {
  std::string name;                        ///< instance name, e.g. "victim:2"
  std::optional<std::string> part;         ///< part name, or none for the whole instance
  std::vector<int> geoms;                  ///< its model geoms
  std::vector<Eigen::Vector3d> corners_W;  ///< corners of its geoms' boxes, metres
  Eigen::Vector3d lo_W, hi_W;              ///< axis-aligned bounds of corners_W, metres
  Eigen::Vector3d centre_W;                ///< centre of its bounds, metres
  double size_m = 0;                       ///< largest side of its bounds, metres
  double min_size_m = 0;                   ///< smallest side (at least 5% of size_m), metres
  double heading_rad = 0;                  ///< heads: heading of the face (+x of the head body)
  double face_z = 0;                       ///< heads: world z of the face's direction (+x)
};

/// The objects of class `spec` in the scene (positions from `d`).
std::vector<Target> FindTargets(const mjModel* m, const mjData* d, const LabelIndex& index,
                                const ClassSpec& spec);

/// Draws a view of `t`: the wanted size of its largest side is log-uniform between
/// 1.15 x min_box_px (scaled up by size_m / min_size_m, so that the smallest side clears
/// the minimum too) and max_box_fraction x image height; for upright-head classes the camera's
/// bearing from the face is drawn inside the yaw bin (face yaw equals that bearing, positive
/// counter- clockwise seen from above), otherwise uniformly. None (no rendering needed) when the
/// drawn spot is not free, the line of sight to the target's centre first hits another
/// geom, the smaller side of the target's projected corners is below min_box_px, (with
/// max_truncation 0) they leave the image by more than 3% of their size, or (parts) more of 8 rays
/// around the part's centre are blocked than min_visible_fraction allows. FindTargets gives
/// upright- face classes only upright heads and face_lying only lying ones (kLyingTiltDeg).
std::optional<CameraSpec> SampleTargetView(const mjModel* m, const mjData* d,
                                           const SceneInstance& scene, const Target& t,
                                           const ClassSpec& spec, std::pair<double, double> yaw_bin,
                                           const DatasetConfig& cfg, Rng& rng);

/// True if a ray from `cam` to the centre of one of `geoms` (up to 4 per body, those
/// whose centre projects into the image) hits that geom first: the view shows one of them
/// (if perhaps smaller than a pixel), so it is refused as a negative without rendering.
/// False proves nothing.
bool SeesAnyGeomCentre(const mjModel* m, const mjData* d, const CameraSpec& cam,
                       const DatasetConfig& cfg, const std::vector<int>& geoms);

/// Draws a free view for negatives: random free spot, random heading, pitch in [-20, 10]
/// degrees. None when the drawn spot is not free.
std::optional<CameraSpec> SampleFreeView(const SceneInstance& scene, const DatasetConfig& cfg,
                                         Rng& rng);

}  // namespace mjr::training
