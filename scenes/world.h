#pragma once
// World templates: eight (or more) USARSim-like sites (office floor, house, street, rubble
// field, reactor hall, warehouse, car park, park), each built from a seed into a complete
// MJCF document with walls, textures, lights and placed objects (victims, chairs, plants,
// confusers and clutter), plus a floor plan of the free space at robot height.
//
// Template data (name, train/test split, description, layout parameters) lives in
// scenes/worlds/<name>.yaml; the code that lays each kind of site out lives in
// scenes/worlds_*.cc. Same name + seed + options gives the same document, byte for byte.

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/mjcf.h"

namespace mjr::scenes {

/// A bad world name, template file or option; what() names the file/value.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One shipped world template.
struct WorldInfo {
  std::string name;         ///< e.g. "office"; the file scenes/worlds/<name>.yaml
  std::string split;        ///< "train" | "test"
  std::string description;  ///< one line
};

/// The shipped worlds, read from scenes/worlds/ (sorted by name). Throws WorldError.
std::vector<WorldInfo> ListWorlds();

/// Folder holding the world template files (the source tree's scenes/worlds/, or the
/// folder named by the environment variable MJRESCUE_WORLDS_DIR when set).
std::filesystem::path WorldsDir();

/// Free floor space at robot height, for placing robots and sampling camera viewpoints.
/// Cell (i, j) covers x in [x0 + i*cell_m, x0 + (i+1)*cell_m), likewise y with j.
struct FloorPlan {
  double cell_m = 0.1;            ///< cell edge, metres
  double x0 = 0, y0 = 0;          ///< world coordinates of the grid's lower corner, metres
  int nx = 0, ny = 0;             ///< cells along x and y
  std::vector<uint8_t> occupied;  ///< row-major ny x nx, 1 = obstacle or outside
  /// True if the disc of radius `clearance_m` around (x, y) (world metres) lies inside the
  /// grid and touches no occupied cell.
  bool IsFree(double x, double y, double clearance_m) const;
  /// Cell value at (i, j); cells outside the grid count as occupied.
  bool Occupied(int i, int j) const;
  /// Fraction of cells that are free, in [0, 1].
  double FreeFraction() const;
};

/// A placed object, for bookkeeping and tests: its body name and world-frame bounds.
struct PlacedObject {
  std::string body;  ///< body name in the document (e.g. "victim:2", "desk:1")
  std::string kind;  ///< asset kind ("victim", "chair", ...) or "structure"
  Aabb bounds_W;     ///< axis-aligned bounds in the world frame, metres
};

/// A complete scene built from a world template (and, for scenarios, extra objects).
struct BuiltScene {
  MjcfDocument doc;                          ///< complete, self-contained
  FloorPlan floor;                           ///< free floor at robot height
  std::string world;                         ///< template name
  std::string split;                         ///< "train" | "test"
  uint64_t seed = 0;                         ///< the seed it was built from
  std::vector<std::string> labelled_bodies;  ///< "<class>:<id>" names in doc, in build order
  // Additions beyond the contract:
  std::vector<Aabb> walls_W;          ///< static structure boxes (walls, pillars), W
  std::vector<PlacedObject> objects;  ///< every placed body (labelled or clutter)
  Aabb site_W;                        ///< the walkable site's extent, W (z = 0..height)
  std::string layout;                 ///< the layout variant chosen by the seed
  std::string lighting;               ///< "sun" | "lamps" | "emergency"
};

/// An object placed at an explicit pose (scenario files); the world places it first and
/// keeps its random objects clear of it.
struct FixedObject {
  std::string kind;                               ///< asset kind (see AssetKinds())
  std::string variant;                            ///< asset variant, "" = random
  std::string id;                                 ///< body becomes "<kind>:<id>"
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< floor centre of the footprint, metres
  double yaw_deg = 0;                             ///< rotation about world z, degrees
  double head_yaw_deg = 0, head_pitch_deg = 0;    ///< victims only, degrees
  std::map<std::string, double> params;           ///< asset parameters
  std::string where;                              ///< "file:line:column" for error messages, or ""
};

/// Optional overrides of the template's defaults; unset = the template/seed decides.
struct WorldOptions {
  std::optional<int> victims;           ///< number of random victims, >= 0
  std::optional<int> chairs;            ///< number of chairs (at desks/tables first), >= 0
  std::optional<int> plants;            ///< number of potted plants, >= 0
  std::optional<int> clutter;           ///< number of clutter/confuser objects, >= 0
  std::optional<std::string> lighting;  ///< "sun" | "lamps" | "emergency"
  std::optional<double> time_of_day_h;  ///< sun worlds: local solar time, hours in [5, 19]
  std::optional<std::string> layout;    ///< a layout variant the template lists
  std::vector<FixedObject> fixed;       ///< objects at explicit poses (placed first)
  /// Throws WorldError naming the offending value.
  void Validate() const;
};

/// Builds world `name` (see ListWorlds()) from `seed`. Throws WorldError for an unknown
/// name or bad options, and when a fixed object intersects a wall or another fixed object.
BuiltScene BuildWorld(const std::string& name, uint64_t seed, const WorldOptions& options = {});

}  // namespace mjr::scenes
