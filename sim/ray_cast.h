#pragma once
// First-hit ray casts against a MuJoCo scene that look through a given set of geoms (a
// sensor's own robot), built on mj_ray.

#include <mujoco/mujoco.h>

#include <vector>

namespace mjr {

/// Result of one cast.
struct RayHit {
  int geom = -1;          ///< first geom hit, -1 = nothing within range
  double distance_m = 0;  ///< distance from the origin to the hit, metres (valid if geom >= 0)
};

/// Casts from p_W along the unit direction dir_W up to max_range_m, ignoring geoms with
/// skip[g] != 0 (skip may be empty) and geoms that mj_ray ignores (fully transparent
/// ones). Uses d's geom poses (mj_kinematics must have run).
RayHit CastRay(const mjModel* m, const mjData* d, const double p_W[3], const double dir_W[3],
               double max_range_m, const std::vector<char>& skip);

}  // namespace mjr
