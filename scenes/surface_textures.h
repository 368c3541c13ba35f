#pragma once
// Procedurally painted surface materials for walls and floors.

#include <string>
#include <vector>

#include "common/random.h"
#include "scenes/mjcf.h"

namespace mjr::scenes {

/// Wall kinds: "brick", "concrete", "tiles", "plaster"; floor kinds: "wood_floor",
/// "asphalt", "grass", "gravel", "carpet".
std::vector<std::string> SurfaceKinds();

/// Paints a texture of `kind` (a 256 x 256 PNG file added to `doc`) with colours drawn
/// from `rng` and adds a 2d material using it; returns the material name,
/// "surface_<kind>_<16 hex digits>". One texture tile covers kSurfaceTileM x kSurfaceTileM
/// of surface: the material is texuniform with texrepeat 1 / kSurfaceTileM per metre.
/// Idempotent: the same rng state gives the same name, added once. Throws
/// std::invalid_argument naming `kind` when unknown.
///
/// Note: MuJoCo 2.2.2 maps a 2d texture on primitive geoms by projecting along the geom's
/// z axis, so planes and the tops of boxes look right but the vertical faces of a box
/// show streaks. For walls use MakeSurfaceBox(), whose faces carry texture coordinates.
std::string MakeSurfaceMaterial(MjcfDocument& doc, const std::string& kind, Rng& rng);

/// Side of the square of surface one texture tile covers, metres.
inline constexpr double kSurfaceTileM = 1.0;

/// A box geom of half extents `half_size_m` (x, y, z) centred on its pos, drawn as a mesh
/// whose six faces have texture coordinates in units of kSurfaceTileM, so that `material`
/// (from MakeSurfaceMaterial) appears at its true scale on every face whatever the size.
/// The mesh "surface_box_<hx>_<hy>_<hz>" (millimetres) is added to `doc` once per size.
/// Collides like a box (MuJoCo uses the mesh's convex hull). Precondition: all halves > 0.
Geom MakeSurfaceBox(MjcfDocument& doc, const std::string& material,
                    const Eigen::Vector3d& half_size_m);

}  // namespace mjr::scenes
