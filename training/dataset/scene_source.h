#pragma once
// Where training images come from: a SceneSource builds, for a (world, seed) pair, a
// loaded MuJoCo model with its data and a free-floor test for placing the camera.
//
// Two sources: MJCF files (static scenes; the seed only drives per-image randomisation)
// and the procedural worlds of scenes/world.h (rebuilt from each seed: layout, textures,
// postures). MakeSceneSource() picks per world name: names ending in ".xml" are files.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "sim/model.h"

namespace mjr::training {

/// A built scene ready to render.
struct SceneInstance {
  std::string world;  ///< world name as configured
  uint64_t seed = 0;  ///< seed the scene was built from
  std::string lighting;  ///< the world's lighting variant ("sun", "lamps", "emergency"), "" = unknown
  MjModelPtr model;
  MjDataPtr data;
  /// True if a disc of radius clearance_m around (x, y) (world metres) is free floor.
  std::function<bool(double x, double y, double clearance_m)> is_free;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  ///< area to sample positions in, metres
};

/// Builds scenes by world name and seed. Implementations are deterministic.
class SceneSource {
 public:
  virtual ~SceneSource() = default;
  /// Builds world `world` from `seed`. Throws std::runtime_error naming the world.
  virtual SceneInstance Build(const std::string& world, uint64_t seed) const = 0;
  /// Throws std::runtime_error if `world` cannot be built (cheap; called before any output).
  virtual void Check(const std::string& world) const { (void)world; }
};

/// Free floor of a loaded model computed from its geoms: a point is free when its disc
/// keeps clear of the x-y bounds of every non-plane geom reaching between 0.02 m and
/// 1.5 m above the floor, and lies inside the largest plane (or the geoms' extent).
void SetFreeSpaceFromModel(SceneInstance* scene);

/// Scenes from MJCF files: world name -> file.
class MjcfSceneSource : public SceneSource {
 public:
  explicit MjcfSceneSource(std::map<std::string, std::filesystem::path> files);
  SceneInstance Build(const std::string& world, uint64_t seed) const override;
  void Check(const std::string& world) const override;

 private:
  std::map<std::string, std::filesystem::path> files_;
};

/// The source for a configuration: MJCF files for the names in `world_files`, the
/// procedural worlds of scenes/world.h for every other name.
std::unique_ptr<SceneSource> MakeSceneSource(
    const std::map<std::string, std::filesystem::path>& world_files);

}  // namespace mjr::training
