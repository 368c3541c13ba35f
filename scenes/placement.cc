#include "scenes/placement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mjr::scenes {

Placer::Placer(const Aabb& site_W, double gap_m) : site_(site_W), gap_(gap_m) {
  if (!(gap_m >= 0)) throw std::invalid_argument("Placer: gap_m " + Num(gap_m) + " must be >= 0");
}

void Placer::AddObstacle(const Aabb& box_W) { obstacles_.push_back(box_W); }

bool Placer::Fits(const Aabb& box_W) const {
  if (box_W.empty()) return false;
  // Inside the site in x-y.
  for (int i = 0; i < 2; ++i) {
    if (box_W.lo[i] < site_.lo[i] || box_W.hi[i] > site_.hi[i]) return false;
  }
  // Clear of everything by the gap: grow one box by the gap and require no overlap.
  Aabb grown = box_W;
  grown.lo -= Eigen::Vector3d::Constant(gap_);
  grown.hi += Eigen::Vector3d::Constant(gap_);
  for (const Aabb& o : obstacles_) {
    if (grown.Intersects(o)) return false;
  }
  for (const Aabb& o : placed_) {
    if (grown.Intersects(o)) return false;
  }
  return true;
}

bool Placer::TryPlace(Body& body, const MjcfDocument& doc, const Eigen::Vector3d& p_W,
                      double yaw_rad) {
  const Eigen::Vector3d old_pos = body.pos;
  const Eigen::Quaterniond old_quat = body.quat;
  body.Place(p_W, yaw_rad);
  const Aabb box = body.Bounds(&doc);
  if (!Fits(box)) {
    body.pos = old_pos;
    body.quat = old_quat;
    return false;
  }
  placed_.push_back(box);
  return true;
}

bool Placer::ForcePlace(Body& body, const MjcfDocument& doc, const Eigen::Vector3d& p_W,
                        double yaw_rad) {
  body.Place(p_W, yaw_rad);
  const Aabb box = body.Bounds(&doc);
  const bool fits = Fits(box);
  placed_.push_back(box);
  return fits;
}

bool Placer::PlaceRandomly(Body& body, const MjcfDocument& doc, const Aabb& region_W, Rng& rng,
                           int attempts, double yaw_lo, double yaw_hi) {
  for (int k = 0; k < attempts; ++k) {
    const double x = rng.Uniform(region_W.lo.x(), region_W.hi.x());
    const double y = rng.Uniform(region_W.lo.y(), region_W.hi.y());
    const double yaw = yaw_hi > yaw_lo ? rng.Uniform(yaw_lo, yaw_hi) : yaw_lo;
    if (TryPlace(body, doc, Eigen::Vector3d(x, y, 0), yaw)) return true;
  }
  return false;
}

FloorPlan RasteriseFloor(const Aabb& site_W, const std::vector<Aabb>& boxes_W, double cell_m,
                         double z_lo_m, double z_hi_m) {
  if (!(cell_m > 0))
    throw std::invalid_argument("RasteriseFloor: cell_m " + Num(cell_m) + " must be > 0");
  FloorPlan f;
  f.cell_m = cell_m;
  f.x0 = site_W.lo.x();
  f.y0 = site_W.lo.y();
  f.nx = std::max(1, static_cast<int>(std::ceil(site_W.size().x() / cell_m - 1e-9)));
  f.ny = std::max(1, static_cast<int>(std::ceil(site_W.size().y() / cell_m - 1e-9)));
  f.occupied.assign(static_cast<size_t>(f.nx) * f.ny, 0);
  for (const Aabb& b : boxes_W) {
    if (b.empty() || b.hi.z() < z_lo_m || b.lo.z() > z_hi_m) continue;
    // Every cell the box touches, even partly.
    const int i0 = std::max(0, static_cast<int>(std::floor((b.lo.x() - f.x0) / cell_m)));
    const int i1 = std::min(f.nx - 1, static_cast<int>(std::floor((b.hi.x() - f.x0) / cell_m)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b.lo.y() - f.y0) / cell_m)));
    const int j1 = std::min(f.ny - 1, static_cast<int>(std::floor((b.hi.y() - f.y0) / cell_m)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f.occupied[static_cast<size_t>(j) * f.nx + i] = 1;
  }
  return f;
}

std::vector<std::pair<int, int>> FindIntersections(const std::vector<Aabb>& boxes_W,
                                                   double tolerance_m) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < boxes_W.size(); ++i)
    for (size_t j = i + 1; j < boxes_W.size(); ++j)
      if (boxes_W[i].Intersects(boxes_W[j], tolerance_m)) out.emplace_back(int(i), int(j));
  return out;
}

Aabb GrownXY(const Aabb& box, double margin_m) {
  Aabb g = box;
  g.lo.x() -= margin_m;
  g.lo.y() -= margin_m;
  g.hi.x() += margin_m;
  g.hi.y() += margin_m;
  return g;
}

}  // namespace mjr::scenes
