#pragma once
// Placing bodies without interpenetration: every placed body's world-frame bounds
// (Body::Bounds()) must stay inside the site and clear of walls and of every body placed
// before it, by at least a gap. Bounds are axis-aligned boxes of the rotated subtree, so
// the test is conservative: two bodies that pass never touch.
//
// Also rasterises the free floor at robot height into a FloorPlan.

#include <Eigen/Geometry>

#include <utility>
#include <vector>

#include "common/random.h"
#include "scenes/mjcf.h"
#include "scenes/world.h"

namespace mjr::scenes {

/// Keeps the boxes already taken and tests new ones against them.
class Placer {
 public:
  /// `site_W`: region whose x-y extent bodies must stay inside (metres, W).
  /// `gap_m`: clearance kept between any two boxes, metres (>= 0).
  Placer(const Aabb& site_W, double gap_m);

  /// Adds a fixed obstacle (wall, pillar, machine), world frame.
  void AddObstacle(const Aabb& box_W);
  /// True if `box_W` lies inside the site (x-y) and keeps `gap_m` from every obstacle and
  /// placed box.
  bool Fits(const Aabb& box_W) const;
  /// Places `body` at `p_W` with yaw `yaw_rad` if its bounds fit, and records them.
  /// Returns false (body unchanged) otherwise.
  bool TryPlace(Body& body, const MjcfDocument& doc, const Eigen::Vector3d& p_W, double yaw_rad);
  /// Like TryPlace but records the box even if it does not fit (explicit poses); returns
  /// whether it fitted.
  bool ForcePlace(Body& body, const MjcfDocument& doc, const Eigen::Vector3d& p_W, double yaw_rad);
  /// Tries up to `attempts` uniformly random positions inside `region_W` (x-y; z = 0) and
  /// yaws in [yaw_lo, yaw_hi) radians. Returns true once one fits.
  bool PlaceRandomly(Body& body, const MjcfDocument& doc, const Aabb& region_W, Rng& rng,
                     int attempts, double yaw_lo = 0, double yaw_hi = 2 * M_PI);

  const Aabb& site() const { return site_; }
  double gap() const { return gap_; }
  /// Walls and other fixed obstacles, W.
  const std::vector<Aabb>& obstacles() const { return obstacles_; }
  /// Boxes of the bodies placed so far, W, in placement order.
  const std::vector<Aabb>& placed() const { return placed_; }

 private:
  Aabb site_;
  double gap_;
  std::vector<Aabb> obstacles_;
  std::vector<Aabb> placed_;
};

/// Rasterises boxes into a floor plan over `site_W` with cells of `cell_m` metres. A cell
/// is occupied when a box covering any part of it overlaps the height band
/// [z_lo_m, z_hi_m] (robot height: the default ignores floor markings and ceilings).
FloorPlan RasteriseFloor(const Aabb& site_W, const std::vector<Aabb>& boxes_W, double cell_m = 0.1,
                         double z_lo_m = 0.03, double z_hi_m = 1.2);

/// Index pairs (i < j) of boxes that overlap by more than `tolerance_m` on every axis.
std::vector<std::pair<int, int>> FindIntersections(const std::vector<Aabb>& boxes_W,
                                                   double tolerance_m = 0.0);

/// The box grown by `margin_m` on every side of x and y (z unchanged).
Aabb GrownXY(const Aabb& box, double margin_m);

}  // namespace mjr::scenes
