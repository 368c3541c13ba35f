#pragma once
// Internal to scenes/: world template files and the site builder that the layout
// functions (worlds_indoor.cc, worlds_outdoor.cc) use.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/random.h"
#include "common/yaml_reader.h"
#include "scenes/asset_factory.h"
#include "scenes/mjcf.h"
#include "scenes/placement.h"
#include "scenes/surface_textures.h"
#include "scenes/world.h"

namespace mjr::scenes::internal {

// ---- World templates ------------------------------------------------------------------

/// A closed range of numbers drawn uniformly.
struct Range {
  double lo = 0, hi = 0;
  double Draw(Rng& rng) const { return hi > lo ? rng.Uniform(lo, hi) : lo; }
};
/// A closed range of integers drawn uniformly.
struct IntRange {
  int lo = 0, hi = 0;
  int Draw(Rng& rng) const { return static_cast<int>(rng.UniformInt(lo, hi)); }
};

/// The contents of scenes/worlds/<name>.yaml.
struct WorldTemplate {
  std::string file;
  std::string name, split, description;
  std::string layout;                     ///< builder: office, house, street, rubble, hall, ...
  std::vector<std::string> variants;      ///< layout variants the builder knows
  Range size_x, size_y, height;           ///< metres
  std::vector<std::string> lighting;      ///< sun, lamps, emergency
  Range time_of_day_h{8, 17};             ///< sun: hours
  std::vector<std::string> floor, walls;  ///< surface kinds
  IntRange victims, chairs, plants, clutter;
  std::vector<std::string> clutter_kinds;
  std::vector<std::string> postures;  ///< victim postures drawn from ("" = any)
};

/// Reads and validates a template file. Throws WorldError with file:line:column.
WorldTemplate LoadWorldTemplate(const std::filesystem::path& file);

// ---- Site builder ---------------------------------------------------------------------

/// A wall face that objects can stand against: the segment a..b (x-y, W) and the unit
/// normal pointing into the free side.
struct WallFace {
  Eigen::Vector2d a, b, normal;
  double height = 3;
};

/// A doorway (an opening down to the floor) in a wall, for plants by doors.
struct DoorSpot {
  int along = 0;      ///< wall direction: 0 = x, 1 = y
  double centre = 0;  ///< centre of the opening along the wall, metres
  double width = 1;   ///< opening width, metres
  double at = 0;      ///< wall centre line across, metres
  double thickness = 0.15;
};

/// An opening in a wall: centre along the wall, width, and bottom/top heights (metres).
/// With a filler kind ("door", "window") the opening is resized to the filler's bounds
/// and the filler placed in it.
struct Opening {
  double centre = 0, width = 1, bottom = 0, top = 2.1;
  std::string filler_kind;  ///< "door", "window" or "" for a plain gap
};

/// The state of one world being built: document, placer, random streams, counters.
class SiteBuilder {
 public:
  SiteBuilder(const WorldTemplate& t, uint64_t seed, const WorldOptions& options);

  const WorldTemplate& tmpl() const { return tmpl_; }
  const WorldOptions& options() const { return options_; }
  BuiltScene& scene() { return scene_; }
  MjcfDocument& doc() { return scene_.doc; }
  Placer& placer() { return placer_; }
  uint64_t seed() const { return seed_; }
  /// Layout stream (sizes, variants, structure).
  Rng& layout_rng() { return layout_rng_; }
  /// Object stream (positions of objects).
  Rng& object_rng() { return object_rng_; }
  double sx() const { return sx_; }  ///< site size along x, metres (centred on 0)
  double sy() const { return sy_; }
  double height() const { return height_; }
  const std::string& variant() const { return scene_.layout; }
  const std::vector<WallFace>& faces() const { return faces_; }

  /// Counts: option override or template range drawn from the layout stream.
  int victims() const { return victims_; }
  int chairs() const { return chairs_; }
  int plants() const { return plants_; }
  int clutter() const { return clutter_; }

  /// A surface material of `kind` (drawn with the surface stream).
  std::string Surface(const std::string& kind);
  /// A surface material of a kind drawn from `kinds`.
  std::string SurfaceFrom(const std::vector<std::string>& kinds);
  /// A plain coloured material (name derived from `name`).
  std::string Colour(const std::string& name, const Eigen::Vector4d& rgba, double specular = 0.2);

  /// Ground plane over the site plus `margin_m` around it.
  void Ground(const std::string& material, double margin_m);
  /// A thin decorative patch on the ground (road, path, markings); not an obstacle.
  void Patch(const std::string& name, const Aabb& xy, const std::string& material, double lift_m);
  /// A static box (wall, pillar, machine): geom in the world body, obstacle, walls_W.
  void StaticBox(const std::string& name, const Aabb& box, const std::string& material);
  /// A static vertical cylinder (tank, pillar, tree trunk) of radius r from z0 to z1.
  void StaticCylinder(const std::string& name, const Eigen::Vector2d& c, double r, double z0,
                      double z1, const std::string& material);
  /// Axis-aligned wall from (x0,y) to (x1,y) (along x) or (x,y0)-(x,y1) (along y) with
  /// openings; records faces on the sides listed (+1 = +normal side, -1, or both).
  void WallX(const std::string& name, double x0, double x1, double y, double thickness, double h,
             const std::string& material, std::vector<Opening> openings, bool face_pos,
             bool face_neg);
  void WallY(const std::string& name, double y0, double y1, double x, double thickness, double h,
             const std::string& material, std::vector<Opening> openings, bool face_pos,
             bool face_neg);
  /// Ceiling slab at height h over the site (geom named "ceiling"; not an obstacle).
  void Ceiling(const std::string& material);

  /// Makes an asset body with its own derived stream (kind, running index).
  Body Make(const std::string& kind, const std::string& variant = "", AssetOptions options = {});
  /// Adds a body that fits at (p, yaw) to the world; false if it does not fit.
  bool PlaceAt(Body body, const std::string& kind, const Eigen::Vector3d& p_W, double yaw_rad);
  /// Tries random poses in `region`; false when none of `attempts` fits.
  bool PlaceIn(const std::string& kind, const Aabb& region, int attempts = 40,
               const std::string& variant = "", AssetOptions options = {});
  bool PlaceBodyIn(Body body, const std::string& kind, const Aabb& region, int attempts,
                   double yaw_lo = 0, double yaw_hi = 2 * M_PI);
  /// Places a body with its back (-x side) against a random wall face (or `face` when
  /// >= 0), its front facing into the room, lifted by `z_m` metres (when > 0, only faces
  /// at least as high as the body's top). Returns true once placed.
  bool PlaceAgainstWall(Body body, const std::string& kind, double z_m, int attempts,
                        int face = -1);
  /// Places `body` next to the box `anchor`, on side `dir` (x-y in W, rounded to the
  /// nearest axis), `extra_gap_m` beyond the placer's gap, facing the anchor when
  /// `face_anchor` (else a random yaw), shifted along the side by up to +-`jitter_m`.
  /// Returns true when it fits.
  bool PlaceBeside(Body body, const std::string& kind, const Aabb& anchor,
                   const Eigen::Vector2d& dir, double extra_gap_m, bool face_anchor,
                   double jitter_m = 0.0);

  /// The world bounds of the last body placed.
  const Aabb& last_bounds() const { return scene_.objects.back().bounds_W; }

  /// Lighting: the option, or drawn from the template list.
  const std::string& lighting() const { return scene_.lighting; }
  /// Adds the lights and headlight for the chosen lighting. Lamps go at `lamp_xy`.
  void Lights(const std::vector<Eigen::Vector2d>& lamp_xy);

  /// Fixed objects from options, placed first. Throws WorldError on a collision.
  void PlaceFixedObjects();
  /// Victims anywhere free (postures from the template), in `region`.
  void ScatterVictims(int count, const Aabb& region);
  /// Plants by wall faces, half of them beside doorways when there are any.
  void PlantsByWalls(int count);
  /// Places `body` against the wall right beside a doorway; false if it does not fit.
  bool PlaceByDoor(Body& body, const std::string& kind, int attempts);
  /// Clutter kinds from the template scattered in `region`; wall-hung kinds go on faces.
  void ScatterClutter(int count, const Aabb& region);
  /// Chairs left to place anywhere free in `region` (after desks/tables took theirs).
  void ScatterChairs(int count, const Aabb& region);

  /// Finishes: floor plan, extent, near/far.
  BuiltScene Finish();

  /// The whole site's x-y region, shrunk by `margin_m`.
  Aabb Region(double margin_m = 0.2) const;
  /// A sub-region [x0,x1] x [y0,y1], z from 0 to height.
  Aabb Box(double x0, double x1, double y0, double y1) const;

  int chairs_placed = 0;  ///< chairs placed so far (desks, tables, scatter)

 private:
  void Wall(int along, const std::string& name, double lo, double hi, double at, double thickness,
            double h, const std::string& material, std::vector<Opening> openings, bool face_pos,
            bool face_neg);
  void AddFace(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& n,
               double h);
  void Record(Body body, const std::string& kind);
  std::string NextId(const std::string& kind);

  WorldTemplate tmpl_;
  WorldOptions options_;
  uint64_t seed_;
  BuiltScene scene_;
  Placer placer_;
  Rng layout_rng_, object_rng_, surface_rng_, light_rng_;
  double sx_ = 20, sy_ = 15, height_ = 3;
  int victims_ = 0, chairs_ = 0, plants_ = 0, clutter_ = 0;
  std::vector<WallFace> faces_;
  std::vector<DoorSpot> doors_;
  std::map<std::string, int> counters_;
  std::map<std::string, int> make_index_;
  int static_count_ = 0;
};

/// The layout functions, one per template `layout` value.
using LayoutFn = std::function<void(SiteBuilder&)>;
const std::map<std::string, LayoutFn>& Layouts();

void LayoutOffice(SiteBuilder& b);
void LayoutHouse(SiteBuilder& b);
void LayoutHall(SiteBuilder& b);
void LayoutWarehouse(SiteBuilder& b);
void LayoutCarPark(SiteBuilder& b);
void LayoutStreet(SiteBuilder& b);
void LayoutRubble(SiteBuilder& b);
void LayoutPark(SiteBuilder& b);

}  // namespace mjr::scenes::internal
