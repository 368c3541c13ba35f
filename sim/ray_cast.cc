#include "sim/ray_cast.h"

namespace mjr {

RayHit CastRay(const mjModel* m, const mjData* d, const double p_W[3], const double dir_W[3],
               double max_range_m, const std::vector<char>& skip) {
  // Cast, and when a skipped geom is hit, cast again from just beyond it.
  constexpr double kStepPast = 1e-6;  // metres
  constexpr int kMaxRecasts = 16;
  double travelled = 0;
  mjtNum p[3] = {p_W[0], p_W[1], p_W[2]};
  const mjtNum v[3] = {dir_W[0], dir_W[1], dir_W[2]};
  for (int i = 0; i < kMaxRecasts; ++i) {
    int geom = -1;
    const mjtNum x = mj_ray(m, d, p, v, nullptr, 1, -1, &geom);
    if (geom < 0 || x < 0 || travelled + x > max_range_m) return {};
    if (skip.empty() || !skip[geom]) return {geom, travelled + x};
    const double advance = x + kStepPast;
    travelled += advance;
    for (int k = 0; k < 3; ++k) p[k] += advance * v[k];
  }
  return {};
}

}  // namespace mjr
