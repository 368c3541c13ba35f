#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/option_error.h"

namespace mjr::mapping {
namespace {

// Largest |coordinate / cell_m| accepted, so that cell indices fit an int with room to spare.
constexpr double kMaxCellIndex = 1e9;

void RequireFinite(const char* what, double v) {
  if (std::isfinite(v)) return;
  throw std::invalid_argument(std::string("OccupancyGrid::Insert: ") + what + " (" +
                              std::to_string(v) + ") must be finite");
}

}  // namespace

void OccupancyGridOptions::Validate() const {
  RequireWithin("cell_m", cell_m, 0.01, 1);
  RequireWithin("hit_log_odds", hit_log_odds, 0.01, 10);
  RequireWithin("miss_log_odds", miss_log_odds, -10, -0.01);
  RequireWithin("min_log_odds", min_log_odds, -50, -0.01);
  RequireWithin("max_log_odds", max_log_odds, 0.01, 50);
  RequireWithin("occupied_probability", occupied_probability, 0.5, 0.999);
  RequireWithin("free_probability", free_probability, 0.001, 0.5);
  RequireWithin("margin_m", margin_m, 0, 100);
  RequireWithin("max_cells", static_cast<double>(max_cells), 1, 1e9);
}

void CellBox::Extend(const Eigen::Vector2i& cell) {
  if (empty()) {
    min = max = cell;
    return;
  }
  min = min.cwiseMin(cell);
  max = max.cwiseMax(cell);
}

bool CellBox::Contains(const Eigen::Vector2i& cell) const {
  return cell.x() >= min.x() && cell.y() >= min.y() && cell.x() <= max.x() &&
         cell.y() <= max.y();
}

OccupancyGrid::OccupancyGrid(OccupancyGridOptions options) : options_(options) {
  options_.Validate();
}

Eigen::Vector2i OccupancyGrid::CellOf(const Eigen::Vector2d& p_W) const {
  return Eigen::Vector2i(static_cast<int>(std::floor(p_W.x() / options_.cell_m)),
                         static_cast<int>(std::floor(p_W.y() / options_.cell_m)));
}

Eigen::Vector2d OccupancyGrid::CellCenter(const Eigen::Vector2i& cell) const {
  return (cell.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * options_.cell_m;
}

size_t OccupancyGrid::Index(const Eigen::Vector2i& cell) const {
  const size_t width = static_cast<size_t>(bounds_.max.x() - bounds_.min.x() + 1);
  return static_cast<size_t>(cell.y() - bounds_.min.y()) * width +
         static_cast<size_t>(cell.x() - bounds_.min.x());
}

double OccupancyGrid::LogOdds(const Eigen::Vector2i& cell) const {
  return bounds_.Contains(cell) ? log_odds_[Index(cell)] : 0.0;
}

double OccupancyGrid::Probability(const Eigen::Vector2d& p_W) const {
  return 1.0 - 1.0 / (1.0 + std::exp(LogOdds(CellOf(p_W))));
}

CellState OccupancyGrid::CellStateOf(const Eigen::Vector2i& cell) const {
  const double p = 1.0 - 1.0 / (1.0 + std::exp(LogOdds(cell)));
  if (p > options_.occupied_probability) return CellState::kOccupied;
  if (p < options_.free_probability) return CellState::kFree;
  return CellState::kUnknown;
}

CellState OccupancyGrid::State(const Eigen::Vector2d& p_W) const {
  return CellStateOf(CellOf(p_W));
}

void OccupancyGrid::Reserve(const CellBox& box) {
  if (!bounds_.empty() && bounds_.Contains(box.min) && bounds_.Contains(box.max)) return;
  // The union of what is held and what is needed, plus the margin on every side.
  CellBox grown = box;
  if (!bounds_.empty()) {
    grown.Extend(bounds_.min);
    grown.Extend(bounds_.max);
  }
  const int margin = static_cast<int>(std::ceil(options_.margin_m / options_.cell_m - 1e-9));
  grown.min -= Eigen::Vector2i(margin, margin);
  grown.max += Eigen::Vector2i(margin, margin);
  const long long width = static_cast<long long>(grown.max.x()) - grown.min.x() + 1;
  const long long height = static_cast<long long>(grown.max.y()) - grown.min.y() + 1;
  if (width * height > options_.max_cells) {
    throw std::length_error("OccupancyGrid: covering the scan needs " + std::to_string(width) +
                            " x " + std::to_string(height) + " cells, more than max_cells (" +
                            std::to_string(options_.max_cells) + ")");
  }
  // Copy the old rows into their place in the new storage.
  std::vector<double> log_odds(static_cast<size_t>(width * height), 0.0);
  std::vector<uint32_t> stamp(log_odds.size(), 0);
  if (!bounds_.empty()) {
    const size_t old_width = static_cast<size_t>(bounds_.max.x() - bounds_.min.x() + 1);
    const size_t column = static_cast<size_t>(bounds_.min.x() - grown.min.x());
    for (int j = bounds_.min.y(); j <= bounds_.max.y(); ++j) {
      const size_t from = static_cast<size_t>(j - bounds_.min.y()) * old_width;
      const size_t to = static_cast<size_t>(j - grown.min.y()) * static_cast<size_t>(width) + column;
      std::copy_n(log_odds_.begin() + from, old_width, log_odds.begin() + to);
      std::copy_n(stamp_.begin() + from, old_width, stamp.begin() + to);
    }
  }
  bounds_ = grown;
  log_odds_ = std::move(log_odds);
  stamp_ = std::move(stamp);
}

void OccupancyGrid::Update(const Eigen::Vector2i& cell, double delta) {
  const size_t i = Index(cell);
  if (stamp_[i] == stamp_now_) return;
  stamp_[i] = stamp_now_;
  log_odds_[i] = std::clamp(log_odds_[i] + delta, options_.min_log_odds, options_.max_log_odds);
  observed_.Extend(cell);
}

void OccupancyGrid::TraceMisses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // Amanatides-Woo in cell units: step into whichever neighbour the segment enters first.
  const Eigen::Vector2d u = a / options_.cell_m, v = b / options_.cell_m;
  Eigen::Vector2i cell = CellOf(a);
  const Eigen::Vector2i end = CellOf(b);
  const Eigen::Vector2d d = v - u;
  int step[2];
  double t_max[2], t_delta[2];
  for (int k = 0; k < 2; ++k) {
    step[k] = end[k] > cell[k] ? 1 : (end[k] < cell[k] ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = t_delta[k] = std::numeric_limits<double>::infinity();
    } else {
      const double boundary = step[k] > 0 ? cell[k] + 1.0 : static_cast<double>(cell[k]);
      t_max[k] = (boundary - u[k]) / d[k];
      t_delta[k] = std::abs(1.0 / d[k]);
    }
  }
  // Exactly |di| + |dj| steps reach the end cell; an axis already at the end is never
  // stepped again, so rounding cannot overshoot.
  const int n = std::abs(end.x() - cell.x()) + std::abs(end.y() - cell.y());
  for (int k = 0; k < n; ++k) {
    Update(cell, options_.miss_log_odds);
    int axis;
    if (cell.x() == end.x()) {
      axis = 1;
    } else if (cell.y() == end.y()) {
      axis = 0;
    } else {
      axis = t_max[0] < t_max[1] ? 0 : 1;
    }
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
}

void OccupancyGrid::Insert(const Eigen::Vector2d& p_W_origin, double yaw_W_rad,
                           double angle_min_rad, double angle_step_rad,
                           const std::vector<double>& ranges_m, double max_range_m) {
  RequireFinite("origin x", p_W_origin.x());
  RequireFinite("origin y", p_W_origin.y());
  RequireFinite("yaw_W_rad", yaw_W_rad);
  RequireFinite("angle_min_rad", angle_min_rad);
  RequireFinite("angle_step_rad", angle_step_rad);
  RequireFinite("max_range_m", max_range_m);
  if (max_range_m < 0) {
    throw std::invalid_argument("OccupancyGrid::Insert: max_range_m (" +
                                std::to_string(max_range_m) + ") must be >= 0");
  }
  const double reach = (p_W_origin.cwiseAbs().maxCoeff() + max_range_m) / options_.cell_m;
  if (reach > kMaxCellIndex) {
    throw std::invalid_argument("OccupancyGrid::Insert: the scan reaches " +
                                std::to_string(reach) + " cells from the origin, beyond 1e9");
  }

  // Each beam's end point (a return or the max-range point) and the box they span.
  struct Beam {
    Eigen::Vector2d p_W;
    bool hit;
  };
  std::vector<Beam> beams;
  beams.reserve(ranges_m.size());
  CellBox box;
  box.Extend(CellOf(p_W_origin));
  for (size_t i = 0; i < ranges_m.size(); ++i) {
    const double r = ranges_m[i];
    if (!std::isfinite(r) || r < 0) continue;
    const bool hit = r < max_range_m;
    const double a = yaw_W_rad + angle_min_rad + static_cast<double>(i) * angle_step_rad;
    const double length = hit ? r : max_range_m;
    const Eigen::Vector2d p = p_W_origin + length * Eigen::Vector2d(std::cos(a), std::sin(a));
    beams.push_back({p, hit});
    box.Extend(CellOf(p));
  }
  Reserve(box);
  ++scans_;
  ++stamp_now_;

  // Hits first, so that a cell struck by one beam and crossed by another stays a hit.
  for (const Beam& b : beams) {
    if (b.hit) Update(CellOf(b.p_W), options_.hit_log_odds);
  }
  for (const Beam& b : beams) TraceMisses(p_W_origin, b.p_W);
}

}  // namespace mjr::mapping
