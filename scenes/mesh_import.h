#pragma once
// Importing a mesh file (anything assimp reads: OBJ, glTF 2.0, COLLADA, PLY, STL, ...)
// as a labelled object of an MJCF document.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "scenes/mjcf.h"

namespace mjr::scenes {

/// Options of ImportMesh().
struct ImportOptions {
  std::string cls;            ///< label class, e.g. "chair"; required, no ':' or '/'
  std::string id;             ///< label id; the body is named "<cls>:<id>"; required
  double height_m = 1.0;      ///< target size, metres: the height (z extent after up-axis
                              ///< conversion) becomes height_m; > 0
  std::string up_axis = "y";  ///< the file's up axis: "x", "y", "z", "-x", "-y", "-z"
};

/// A mesh file could not be read or converted; what() names the file and the reason.
class MeshImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `file` with assimp (all meshes of the scene, node transforms applied), converts
/// its up axis to z, scales it uniformly so its height is options.height_m, moves its
/// origin to the centre of its footprint on the floor (lowest point at z = 0), and adds
/// to `doc` one OBJ mesh per source material (with texture coordinates) plus the diffuse
/// texture as a PNG (embedded or external image files; the material's diffuse colour when
/// there is none). Returns the body "<cls>:<id>", not yet placed, whose geoms are named
/// after the source meshes. Throws MeshImportError naming the file (missing, unreadable,
/// no triangles) and std::invalid_argument for bad options.
Body ImportMesh(MjcfDocument& doc, const std::filesystem::path& file, const ImportOptions& options);

}  // namespace mjr::scenes
