#pragma once
// Confusers and clutter: cars, tyres, balls, signs, pictures, posters, furniture, boxes,
// barrels, debris, rubble, doors and windows. Each is labelled "<kind>:<id>".

#include <string>
#include <vector>

#include "scenes/asset_factory.h"

namespace mjr::scenes {

/// The clutter kinds this file builds (AssetKinds() minus victim, chair, plant).
const std::vector<std::string>& ClutterKinds();

/// Variants of a clutter kind ({"default"} when it has one design). Throws
/// std::invalid_argument for an unknown kind.
const std::vector<std::string>& ClutterVariants(const std::string& kind);

/// Builds "<kind>:<id>". Cars have four named "wheel" geoms (tyre + hub cap). Pictures
/// and posters are painted textures on thin plates (+x is the painted side); doors and
/// windows are free-standing frames as thick as a wall (0.12 m, along x).
Body MakeClutter(MjcfDocument& doc, const std::string& kind, const std::string& id, Rng& rng,
                 const AssetOptions& options);

}  // namespace mjr::scenes
