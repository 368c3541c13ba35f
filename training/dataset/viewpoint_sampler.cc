#include "training/dataset/viewpoint_sampler.h"

#include <algorithm>
#include <cmath>

namespace mjr::training {
namespace {

constexpr double kDeg = M_PI / 180.0;

Target MakeTarget(const mjModel* m, const mjData* d, const LabelIndex& index,
                  const std::string& name, std::optional<std::string> part,
                  const std::vector<int>& geoms) {
  Target t;
  t.name = name;
  t.part = std::move(part);
  t.geoms = geoms;
  // World corners of the geoms' boxes around their surface points (bounding spheres for
  // geoms without points, such as planes).
  for (int g : geoms) {
    const Eigen::Vector3d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    Eigen::Matrix3d R;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->geom_xmat[9 * g + i];
    auto [lo, hi] = index.geom_box(g);
    if ((lo.array() > hi.array()).any()) {
      const double r = m->geom_rbound[g] > 0 ? m->geom_rbound[g] : 0.05;
      lo = Eigen::Vector3d::Constant(-r);
      hi = Eigen::Vector3d::Constant(r);
      R.setIdentity();
    }
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d q((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                              (c & 4) ? hi.z() : lo.z());
      t.corners_W.push_back(p + R * q);
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& c : t.corners_W) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  t.lo_W = lo;
  t.hi_W = hi;
  t.centre_W = 0.5 * (lo + hi);
  t.size_m = (hi - lo).maxCoeff();
  t.min_size_m = std::max((hi - lo).minCoeff(), 0.05 * t.size_m);
  const int b = m->geom_bodyid[geoms.front()];
  t.heading_rad = std::atan2(d->xmat[9 * b + 3], d->xmat[9 * b + 0]);
  t.face_z = d->xmat[9 * b + 6];
  return t;
}

}  // namespace

std::vector<Target> FindTargets(const mjModel* m, const mjData* d, const LabelIndex& index,
                                const ClassSpec& spec) {
  std::vector<Target> out;
  if (spec.source == ClassSource::kInstance) {
    for (const auto& inst : index.instances()) {
      if (inst.cls == spec.object_class && !inst.geoms.empty()) {
        out.push_back(MakeTarget(m, d, index, inst.name, std::nullopt, inst.geoms));
      }
    }
    return out;
  }
  for (const auto& p : index.parts()) {
    const auto& inst = index.instances()[p.instance];
    if (inst.cls != spec.object_class || p.geoms.empty()) continue;
    const bool head = p.name == "head";
    const bool hand = p.name.rfind("hand", 0) == 0;
    bool wanted = spec.source == ClassSource::kHandPart ? hand : head;
    if (wanted && head) {
      // Only heads of the class's posture: an upright face class never aims at a lying head.
      const int b = m->geom_bodyid[p.geoms.front()];
      const double tilt =
          std::acos(std::clamp(static_cast<double>(d->xmat[9 * b + 8]), -1.0, 1.0)) / kDeg;
      wanted = (spec.source == ClassSource::kHeadLying) == (tilt > kLyingTiltDeg);
    }
    if (wanted) {
      out.push_back(MakeTarget(m, d, index, inst.name, p.name, p.geoms));
    }
  }
  return out;
}

std::optional<CameraSpec> SampleTargetView(const mjModel* m, const mjData* d,
                                           const SceneInstance& scene, const Target& t,
                                           const ClassSpec& spec, std::pair<double, double> yaw_bin,
                                           const DatasetConfig& cfg, Rng& rng) {
  const ViewpointOptions& v = cfg.viewpoint;
  // Distance for a wanted size in pixels.
  const double fy = 0.5 * cfg.height / std::tan(0.5 * cfg.fovy_deg * kDeg);
  // The wanted size is that of the largest side; its lower end is raised so that the
  // smallest side too clears the minimum box size.
  const double hi_px = std::max(1.15 * cfg.filters.min_box_px, v.max_box_fraction * cfg.height);
  const double lo_px = std::min(hi_px, 1.15 * cfg.filters.min_box_px * t.size_m / t.min_size_m);
  const double want_px = std::exp(rng.Uniform(std::log(lo_px), std::log(hi_px)));
  const double dist = std::max(fy * t.size_m / want_px, v.min_distance_m + 0.5 * t.size_m);
  // Bearing of the camera seen from the object.
  double bearing;
  const double margin = std::min(3.0, 0.25 * (yaw_bin.second - yaw_bin.first));
  const bool lying_bin = spec.source == ClassSource::kHeadLying &&
                         (yaw_bin.first > -180 || yaw_bin.second < 180);
  if (lying_bin && t.face_z < -0.5) {
    // A face turned to the ground is seen from behind by any camera above the floor.
    return std::nullopt;
  }
  if (spec.source == ClassSource::kHeadUpright || (lying_bin && std::abs(t.face_z) < 0.7)) {
    // Upright faces, and lying faces that look sideways: the bearing decides the yaw.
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
    if (!sees_target(Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                     d->geom_xpos[3 * g + 2]))) {
      return std::nullopt;
    }
  }
  // Parts (heads, hands) are small and often half hidden: rays to 8 points around the
  // centre, at 0.6 of the part's half size across the line of sight, estimate how much of
  // it shows. A point is blocked when the first geom hit is another (not a floor plane)
  // nearer than the part's centre. Views with more blocked points than the minimum visible
  // fraction allows are skipped.
  if (spec.source != ClassSource::kInstance) {
    const Eigen::Vector3d fwd = dir.normalized();
    Eigen::Vector3d side = fwd.cross(Eigen::Vector3d::UnitZ());
    side = side.norm() > 1e-6 ? side.normalized() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d up = side.cross(fwd);
    const double off = 0.6 * 0.5 * t.size_m, D = dir.norm();
    const int allowed =
        static_cast<int>(std::floor(8 * (1.0 - cfg.filters.min_visible_fraction) + 0.5));
    int blocked = 0;
    for (int i = 0; i < 8 && blocked <= allowed; ++i) {
      const double a = i * M_PI / 4;
      const Eigen::Vector3d q = t.centre_W + off * (std::cos(a) * side + std::sin(a) * up);
      const Eigen::Vector3d v = (q - p).normalized();
      int hit = -1;
      const double dist = mj_ray(m, d, p.data(), v.data(), groups, 1, -1, &hit);
      if (hit < 0 || m->geom_type[hit] == mjGEOM_PLANE) continue;
      if (std::find(t.geoms.begin(), t.geoms.end(), hit) != t.geoms.end()) continue;
      if (dist < D) ++blocked;
    }
    if (blocked > allowed) return std::nullopt;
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
  for (const Eigen::Vector3d& q_W : t.corners_W) {
    const Eigen::Vector3d q_C = X_CW * q_W;
    if (q_C.z() <= 0.01) return std::nullopt;
    const Eigen::Vector2d uv = k.Project(q_C);
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  // The projected corners bound the object's image, so a box below the minimum size
  // here is below it in the image too.
  if (std::min(u1 - u0, v1 - v0) < cfg.filters.min_box_px) return std::nullopt;
  if (cfg.filters.max_truncation <= 0) {
    const double mu = 0.03 * (u1 - u0), mv = 0.03 * (v1 - v0);
    if (u0 < -mu || v0 < -mv || u1 > cfg.width + mu || v1 > cfg.height + mv) return std::nullopt;
  }
  return c;
}

bool SeesAnyGeomCentre(const mjModel* m, const mjData* d, const CameraSpec& cam,
                       const DatasetConfig& cfg, const std::vector<int>& geoms) {
  const Eigen::Isometry3d X_CW = FreeCameraPose(cam.p_WC, cam.yaw_deg, cam.pitch_deg).inverse();
  const CameraIntrinsics k = MakeIntrinsics(cfg.width, cfg.height, cfg.fovy_deg, 0.01, 100);
  mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};
  std::vector<std::pair<int, int>> tried;  // (body, rays cast)
  for (int g : geoms) {
    const int b = m->geom_bodyid[g];
    auto it = std::find_if(tried.begin(), tried.end(), [b](const auto& t) { return t.first == b; });
    if (it == tried.end()) it = tried.insert(tried.end(), {b, 0});
    if (it->second >= 4) continue;
    const Eigen::Vector3d c_W(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                              d->geom_xpos[3 * g + 2]);
    const Eigen::Vector3d c_C = X_CW * c_W;
    if (c_C.z() <= 0.05) continue;
    const Eigen::Vector2d uv = k.Project(c_C);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() >= cfg.width || uv.y() >= cfg.height) continue;
    ++it->second;
    const Eigen::Vector3d v = c_W - cam.p_WC;
    int hit = -1;
    mj_ray(m, d, cam.p_WC.data(), v.data(), groups, 1, -1, &hit);
    if (hit == g) return true;
  }
  return false;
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
