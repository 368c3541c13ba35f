#include "training/viewpoint_sampler.h"

#include <algorithm>
#include <cmath>

namespace mjr::training {
namespace {

constexpr double kDeg = M_PI / 180.0;

Target MakeTarget(const mjModel* m, const mjData* d, const std::string& name,
                  std::optional<std::string> part, const std::vector<int>& geoms) {
  Target t;
  t.name = name;
  t.part = std::move(part);
  t.geoms = geoms;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int g : geoms) {
    const Eigen::Vector3d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const double r = m->geom_rbound[g] > 0 ? m->geom_rbound[g] : 0.05;
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  t.lo_W = lo;
  t.hi_W = hi;
  t.centre_W = 0.5 * (lo + hi);
  t.size_m = (hi - lo).maxCoeff();
  const int b = m->geom_bodyid[geoms.front()];
  t.heading_rad = std::atan2(d->xmat[9 * b + 3], d->xmat[9 * b + 0]);
  return t;
}

}  // namespace

std::vector<Target> FindTargets(const mjModel* m, const mjData* d, const LabelIndex& index,
                                const ClassSpec& spec) {
  std::vector<Target> out;
  if (spec.source == ClassSource::kInstance) {
    for (const auto& inst : index.instances()) {
      if (inst.cls == spec.object_class && !inst.geoms.empty()) {
        out.push_back(MakeTarget(m, d, inst.name, std::nullopt, inst.geoms));
      }
    }
    return out;
  }
  for (const auto& p : index.parts()) {
    const auto& inst = index.instances()[p.instance];
    if (inst.cls != spec.object_class || p.geoms.empty()) continue;
    const bool head = p.name == "head";
    const bool hand = p.name.rfind("hand", 0) == 0;
    if (spec.source == ClassSource::kHandPart ? hand : head) {
      out.push_back(MakeTarget(m, d, inst.name, p.name, p.geoms));
    }
  }
  return out;
}

std::optional<CameraSpec> SampleTargetView(const mjModel* m, const mjData* d,
                                           const SceneInstance& scene,
                                           const Target& t, const ClassSpec& spec,
                                           std::pair<double, double> yaw_bin,
                                           const DatasetConfig& cfg, Rng& rng) {
  const ViewpointOptions& v = cfg.viewpoint;
  // Distance for a wanted size in pixels.
  const double fy = 0.5 * cfg.height / std::tan(0.5 * cfg.fovy_deg * kDeg);
  const double lo_px = 1.15 * cfg.filters.min_box_px;
  const double hi_px = std::max(lo_px, v.max_box_fraction * cfg.height);
  const double want_px = std::exp(rng.Uniform(std::log(lo_px), std::log(hi_px)));
  const double dist = std::max(fy * t.size_m / want_px, v.min_distance_m + 0.5 * t.size_m);
  // Bearing of the camera seen from the object.
  double bearing;
  if (spec.source == ClassSource::kHeadUpright) {
    const double margin = std::min(3.0, 0.25 * (yaw_bin.second - yaw_bin.first));
    bearing = t.heading_rad + rng.Uniform(yaw_bin.first + margin, yaw_bin.second - margin) * kDeg;
  } else {
    bearing = rng.Uniform(-M_PI, M_PI);
  }
  const double h = rng.Uniform(v.height_min_m, v.height_max_m);
  const double dz = t.centre_W.z() - h;
  const double dh = std::sqrt(std::max(dist * dist - dz * dz, 0.09));
  const Eigen::Vector3d p(t.centre_W.x() + dh * std::cos(bearing),
                          t.centre_W.y() + dh * std::sin(bearing), h);
  const double yaw_jit = rng.Normal(0, v.aim_jitter_deg);
  const double pitch_jit = rng.Normal(0, v.aim_jitter_deg);
  if (!scene.is_free(p.x(), p.y(), v.clearance_m)) return std::nullopt;
  // Line of sight: the first geom hit towards the centre must belong to the target.
  const Eigen::Vector3d dir = t.centre_W - p;
  mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};
  auto sees_target = [&](const Eigen::Vector3d& q_W) {
    const Eigen::Vector3d v = q_W - p;
    int hit = -1;
    mj_ray(m, d, p.data(), v.data(), groups, 1, -1, &hit);
    return hit >= 0 && std::find(t.geoms.begin(), t.geoms.end(), hit) != t.geoms.end();
  };
  if (!sees_target(t.centre_W)) return std::nullopt;
  // Occlusion estimate: the centre of every geom of the target (up to 24) must be seen
  // first, so views with the target partly hidden are mostly skipped without rendering.
  const size_t step = std::max<size_t>(1, t.geoms.size() / 24);
  for (size_t i = 0; i < t.geoms.size(); i += step) {
    const int g = t.geoms[i];
    if (!sees_target(Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]))) {
      return std::nullopt;
    }
  }
  CameraSpec c;
  c.p_WC = p;
  c.yaw_deg = std::atan2(dir.y(), dir.x()) / kDeg + yaw_jit;
  c.pitch_deg = std::clamp(std::atan2(dir.z(), dh) / kDeg + pitch_jit, -80.0, 80.0);
  c.fovy_deg = cfg.fovy_deg;
  // Projected conservative bounds: skip views that cannot pass the size/truncation filters.
  const Eigen::Isometry3d X_CW = FreeCameraPose(p, c.yaw_deg, c.pitch_deg).inverse();
  const CameraIntrinsics k = MakeIntrinsics(cfg.width, cfg.height, cfg.fovy_deg, 0.01, 100);
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d q_W((corner & 1) ? t.hi_W.x() : t.lo_W.x(), (corner & 2) ? t.hi_W.y() : t.lo_W.y(),
                              (corner & 4) ? t.hi_W.z() : t.lo_W.z());
    const Eigen::Vector3d q_C = X_CW * q_W;
    if (q_C.z() <= 0.01) return std::nullopt;
    const Eigen::Vector2d uv = k.Project(q_C);
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  if (std::max(u1 - u0, v1 - v0) < cfg.filters.min_box_px) return std::nullopt;
  if (cfg.filters.max_truncation <= 0) {
    const double mu = 0.1 * (u1 - u0), mv = 0.1 * (v1 - v0);
    if (u0 < -mu || v0 < -mv || u1 > cfg.width + mu || v1 > cfg.height + mv) return std::nullopt;
  }
  return c;
}

std::optional<CameraSpec> SampleFreeView(const SceneInstance& scene, const DatasetConfig& cfg,
                                         Rng& rng) {
  const ViewpointOptions& v = cfg.viewpoint;
  const Eigen::Vector3d p(rng.Uniform(scene.x_lo, scene.x_hi), rng.Uniform(scene.y_lo, scene.y_hi),
                          rng.Uniform(v.height_min_m, v.height_max_m));
  const double yaw = rng.Uniform(-180, 180);
  const double pitch = rng.Uniform(-20, 10);
  if (!scene.is_free(p.x(), p.y(), v.clearance_m)) return std::nullopt;
  CameraSpec c;
  c.p_WC = p;
  c.yaw_deg = yaw;
  c.pitch_deg = pitch;
  c.fovy_deg = cfg.fovy_deg;
  return c;
}

}  // namespace mjr::training
