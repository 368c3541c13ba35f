#pragma once
// Procedural potted plants.

#include <string>
#include <vector>

#include "scenes/asset_factory.h"

namespace mjr::scenes {

/// Plant designs: "fern", "ficus", "palm", "cactus", "bush".
const std::vector<std::string>& PlantDesigns();

/// Builds "plant:<id>": a pot (cylinder, tapered or square, lighter than the foliage) and
/// many leaves; total height 0.3-2.2 m (param "height_m"). Named parts: pot, foliage.
Body MakePlant(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options);

}  // namespace mjr::scenes
