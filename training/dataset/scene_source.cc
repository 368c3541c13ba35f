#include "training/dataset/scene_source.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mjr::training {
namespace {

struct Box2 {
  double x0, y0, x1, y1;
};

// World-frame half extents of a geom (conservative for ellipsoids/cylinders/meshes).
Eigen::Vector3d HalfExtents(const mjModel* m, const mjData* d, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;
  Eigen::Vector3d h;
  auto abs_row = [&](int i, const Eigen::Vector3d& local) {
    return std::abs(R[3 * i + 0]) * local.x() + std::abs(R[3 * i + 1]) * local.y() +
           std::abs(R[3 * i + 2]) * local.z();
  };
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE:
      for (int i = 0; i < 3; ++i) h[i] = std::abs(R[3 * i + 2]) * s[1] + s[0];
      return h;
    case mjGEOM_CYLINDER:
      for (int i = 0; i < 3; ++i) h[i] = std::abs(R[3 * i + 2]) * s[1] + s[0];
      return h;
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      for (int i = 0; i < 3; ++i) h[i] = abs_row(i, Eigen::Vector3d(s[0], s[1], s[2]));
      return h;
    default:
      return Eigen::Vector3d::Constant(m->geom_rbound[g]);
  }
}

}  // namespace

void SetFreeSpaceFromModel(SceneInstance* scene) {
  const mjModel* m = scene->model.get();
  const mjData* d = scene->data.get();
  std::vector<Box2> obstacles;
  Box2 extent{1e300, 1e300, -1e300, -1e300};
  Box2 plane{0, 0, 0, 0};
  double plane_area = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const mjtNum* p = d->geom_xpos + 3 * g;
    if (m->geom_type[g] == mjGEOM_PLANE) {
      const double a = m->geom_size[3 * g] * m->geom_size[3 * g + 1];
      if (a > plane_area && m->geom_size[3 * g] > 0) {
        plane_area = a;
        plane = {p[0] - m->geom_size[3 * g], p[1] - m->geom_size[3 * g + 1],
                 p[0] + m->geom_size[3 * g], p[1] + m->geom_size[3 * g + 1]};
      }
      continue;
    }
    if (m->geom_group[g] > 2) continue;  // hidden groups
    const Eigen::Vector3d h = HalfExtents(m, d, g);
    if (p[2] + h.z() < 0.02 || p[2] - h.z() > 1.5) continue;
    const Box2 b{p[0] - h.x(), p[1] - h.y(), p[0] + h.x(), p[1] + h.y()};
    obstacles.push_back(b);
    extent = {std::min(extent.x0, b.x0), std::min(extent.y0, b.y0), std::max(extent.x1, b.x1),
              std::max(extent.y1, b.y1)};
  }
  const Box2 area = plane_area > 0 ? plane : extent;
  if (area.x0 >= area.x1 || area.y0 >= area.y1) {
    throw std::runtime_error("world '" + scene->world +
                             "': no floor plane and no geoms to bound it");
  }
  scene->x_lo = area.x0;
  scene->y_lo = area.y0;
  scene->x_hi = area.x1;
  scene->y_hi = area.y1;
  scene->is_free = [obstacles, area](double x, double y, double c) {
    if (x - c < area.x0 || x + c > area.x1 || y - c < area.y0 || y + c > area.y1) return false;
    for (const Box2& b : obstacles) {
      const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
      const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
      if (dx * dx + dy * dy < c * c || (dx == 0 && dy == 0)) return false;
    }
    return true;
  };
}

MjcfSceneSource::MjcfSceneSource(std::map<std::string, std::filesystem::path> files)
    : files_(std::move(files)) {}

void MjcfSceneSource::Check(const std::string& world) const {
  if (!files_.count(world)) throw std::runtime_error("world '" + world + "': no MJCF file for it");
}

SceneInstance MjcfSceneSource::Build(const std::string& world, uint64_t seed) const {
  const auto it = files_.find(world);
  if (it == files_.end()) throw std::runtime_error("world '" + world + "': no MJCF file for it");
  SceneInstance s;
  s.world = world;
  s.seed = seed;
  s.model = LoadModelFromFile(it->second);
  s.data = MakeData(s.model.get());
  SetFreeSpaceFromModel(&s);
  return s;
}

}  // namespace mjr::training
