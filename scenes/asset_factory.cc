#include "scenes/asset_factory.h"

#include <stdexcept>

#include "scenes/chair.h"
#include "scenes/clutter.h"
#include "scenes/plant.h"
#include "scenes/victim.h"

namespace mjr::scenes {

std::vector<std::string> AssetKinds() {
  std::vector<std::string> kinds = {"victim", "chair", "plant"};
  for (const auto& k : ClutterKinds()) kinds.push_back(k);
  return kinds;
}

std::vector<std::string> AssetVariants(const std::string& kind) {
  if (kind == "victim") return VictimPostures();
  if (kind == "chair") return ChairDesigns();
  if (kind == "plant") return PlantDesigns();
  return ClutterVariants(kind);
}

Body MakeAsset(MjcfDocument& doc, const std::string& kind, const std::string& id, Rng& rng,
               const AssetOptions& options) {
  if (id.empty() || id.find_first_of(":/ \"<>&") != std::string::npos) {
    throw std::invalid_argument("asset '" + kind + "': bad id '" + id +
                                "' (empty, or has one of : / space \" < > &)");
  }
  if (!options.variant.empty()) {
    bool known = false;
    for (const auto& v : AssetVariants(kind)) known = known || v == options.variant;
    if (!known)
      throw std::invalid_argument("asset '" + kind + "': unknown variant '" + options.variant +
                                  "'");
  }
  if (kind == "victim") return MakeVictim(doc, id, rng, options);
  if (kind == "chair") return MakeChair(doc, id, rng, options);
  if (kind == "plant") return MakePlant(doc, id, rng, options);
  return MakeClutter(doc, kind, id, rng, options);
}

}  // namespace mjr::scenes
