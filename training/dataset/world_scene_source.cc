// The procedural-world scene source (scenes/world.h) and MakeSceneSource().

#include <stdexcept>

#include "scenes/world.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {
namespace {

// Builds scenes/world.h worlds and loads them from memory.
class WorldSceneSource : public SceneSource {
 public:
  explicit WorldSceneSource(std::map<std::string, std::filesystem::path> files)
      : files_(std::move(files)) {}

  void Check(const std::string& world) const override {
    if (files_.count(world)) return;
    std::string known;
    for (const auto& w : scenes::ListWorlds()) {
      if (w.name == world) return;
      known += (known.empty() ? "" : ", ") + w.name;
    }
    throw std::runtime_error("unknown world '" + world + "' (known: " + known +
                             ", or an MJCF *.xml file)");
  }

  SceneInstance Build(const std::string& world, uint64_t seed) const override {
    if (files_.count(world)) return MjcfSceneSource(files_).Build(world, seed);
    scenes::BuiltScene built = scenes::BuildWorld(world, seed);
    SceneInstance s;
    s.world = world;
    s.seed = seed;
    s.lighting = built.lighting;
    s.model = scenes::LoadDocument(built.doc, world);
    s.data = MakeData(s.model.get());
    const scenes::FloorPlan floor = built.floor;
    s.is_free = [floor](double x, double y, double c) { return floor.IsFree(x, y, c); };
    s.x_lo = floor.x0;
    s.y_lo = floor.y0;
    s.x_hi = floor.x0 + floor.nx * floor.cell_m;
    s.y_hi = floor.y0 + floor.ny * floor.cell_m;
    return s;
  }

 private:
  std::map<std::string, std::filesystem::path> files_;
};

}  // namespace

std::unique_ptr<SceneSource> MakeSceneSource(
    const std::map<std::string, std::filesystem::path>& world_files) {
  return std::make_unique<WorldSceneSource>(world_files);
}

}  // namespace mjr::training
