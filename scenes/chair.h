#pragma once
// Procedural chairs.

#include <string>
#include <vector>

#include "scenes/asset_factory.h"

namespace mjr::scenes {

/// Chair designs: "wooden" (four legs), "office" (swivel, five-star base), "plastic"
/// (stackable shell), "armchair", "folding", "stool".
const std::vector<std::string>& ChairDesigns();

/// Builds "chair:<id>": seat height 0.40-0.50 m (param "seat_height_m"), randomised widths,
/// back heights and colours. Named parts: seat, back (when it has one).
Body MakeChair(MjcfDocument& doc, const std::string& id, Rng& rng, const AssetOptions& options);

}  // namespace mjr::scenes
