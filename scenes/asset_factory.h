#pragma once
// Procedural assets by kind: victims, chairs, plants, confusers and clutter.
//
// Every asset is built from an Rng and a few named options, so the same seed gives the
// same MJCF text and the same asset file bytes. An asset is returned as a Body, not yet
// placed: its origin is on the floor (z = 0 is the lowest point) at the centre of its
// footprint, +x is its front and z is up. Place it with Body::Place(); its Bounds(&doc)
// encloses every geom, so assets placed with non-overlapping bounds never interpenetrate.
//
// Labelled kinds get the body name "<class>:<id>" with class = kind (e.g. "victim:3",
// "car:2"). Ids must be unique per kind within one document (names of materials, meshes
// and files are derived from "<kind>_<id>").

#include <map>
#include <string>
#include <vector>

#include "common/random.h"
#include "scenes/mjcf.h"

namespace mjr::scenes {

/// Every kind MakeAsset() knows: "victim", "chair", "plant", "car", "tyre", "ball",
/// "round_sign", "picture", "poster", "table", "desk", "shelf", "box", "barrel", "debris",
/// "rubble", "door", "window".
std::vector<std::string> AssetKinds();

/// The named designs of `kind` (victim postures, chair designs, ...), never empty; kinds
/// with a single design return {"default"}. Throws std::invalid_argument for an unknown kind.
std::vector<std::string> AssetVariants(const std::string& kind);

/// Options of one asset.
struct AssetOptions {
  /// Design, one of AssetVariants(kind): chair "wooden", "office", "plastic", "armchair",
  /// "folding", "stool"; plant "fern", "ficus", "palm", "cactus", "bush"; victim posture
  /// "standing", "sitting", "kneeling", "lying_back", "lying_front", "lying_side", "buried".
  /// "" = drawn at random among the variants.
  std::string variant;
  /// Victims: head rotation about the neck's vertical axis, degrees; positive turns the
  /// face to the victim's left (counter-clockwise seen from above when standing).
  double head_yaw_deg = 0;
  /// Victims: head rotation about the ears' axis, degrees; positive looks up.
  double head_pitch_deg = 0;
  /// Optional named numbers overriding random draws, e.g. victims "height_m" (1.5-1.95),
  /// plants "height_m", chairs "seat_height_m"; unknown names are ignored.
  std::map<std::string, double> params;
};

/// Adds the asset's textures, materials, meshes (and their files) to `doc` and returns
/// its body (see the file comment for frame and naming). Throws std::invalid_argument
/// naming the kind or variant when unknown.
Body MakeAsset(MjcfDocument& doc, const std::string& kind, const std::string& id, Rng& rng,
               const AssetOptions& options = {});

}  // namespace mjr::scenes
