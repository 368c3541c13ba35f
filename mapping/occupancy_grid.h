#pragma once
// A 2-D log-odds occupancy grid built from laser scans and the poses they were taken from.
// Cells are squares of the world plane W indexed by integers: cell (i, j) covers
// [i c, (i + 1) c) x [j c, (j + 1) c) for cell size c, so a cell's index never changes as
// the grid grows. Storage grows to cover whatever a scan touches (plus a margin); cells
// never observed hold log-odds 0 (probability 0.5, unknown). No randomness: the same
// scans in the same order give the same grid.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mjr::mapping {

/// Options of the grid. The issue asks for 5-10 cm cells; 0.1 m is the default.
struct OccupancyGridOptions {
  double cell_m = 0.1;  ///< cell side, metres, in [0.01, 1]
  /// Log-odds added to the cell a beam ends in (a return), in [0.01, 10]. 0.85 is p = 0.70.
  double hit_log_odds = 0.85;
  /// Log-odds added to every cell a beam crosses before its end, in [-10, -0.01]. -0.4 is
  /// p = 0.40.
  double miss_log_odds = -0.4;
  double min_log_odds = -4.0;  ///< clamp, in [-50, -0.01]; -4 is p = 0.018
  double max_log_odds = 4.0;   ///< clamp, in [0.01, 50]; 4 is p = 0.982
  /// State(): occupied when the cell's probability is above this, in [0.5, 0.999].
  double occupied_probability = 0.55;
  /// State(): free when the cell's probability is below this, in [0.001, 0.5]. A cell at
  /// exactly 0.5 (never observed, or hits and misses that cancel) is unknown.
  double free_probability = 0.45;
  /// When the grid grows it allocates this much beyond what a scan touches, so that the
  /// next scans rarely reallocate, metres, in [0, 100].
  double margin_m = 2.0;
  /// Most cells the grid may hold (12 bytes each), in [1, 1e9]; Insert() throws
  /// std::length_error rather than grow past it. 16e6 is 400 m x 400 m at 0.1 m.
  long max_cells = 16'000'000;

  /// Throws std::invalid_argument naming the first bad field and its value.
  void Validate() const;
};

/// What a cell is believed to be.
enum class CellState { kUnknown, kFree, kOccupied };

/// An inclusive box of cell indices; empty when any max < min.
struct CellBox {
  Eigen::Vector2i min{0, 0};   ///< lowest (i, j)
  Eigen::Vector2i max{-1, -1}; ///< highest (i, j), inclusive
  bool empty() const { return max.x() < min.x() || max.y() < min.y(); }
  /// Grows the box to hold `cell`.
  void Extend(const Eigen::Vector2i& cell);
  bool Contains(const Eigen::Vector2i& cell) const;
};

/// The grid. Copyable (plain data).
class OccupancyGrid {
 public:
  /// Throws std::invalid_argument when `options` are invalid.
  explicit OccupancyGrid(OccupancyGridOptions options = {});

  /// Inserts one planar scan taken from `p_W_origin` (metres) with heading `yaw_W_rad`
  /// (the scanner's +x about world z from world +x, counter-clockwise). Beam i points at
  /// yaw_W_rad + angle_min_rad + i angle_step_rad and reads ranges_m[i] metres. A beam
  /// with range < max_range_m ends in a return: the cells it crosses are misses and the
  /// cell of its end point a hit. A beam at or beyond max_range_m had no return: the
  /// cells it crosses up to max_range_m (not the one there) are misses, nothing is a hit.
  /// Beams with a negative or non-finite range are ignored. Within one scan every cell is
  /// updated at most once, and a hit outweighs a miss (a wall cell grazed by one beam and
  /// struck by another is a hit), so the result does not depend on the beam order. Cells
  /// are traversed exactly (Amanatides-Woo). Throws std::invalid_argument for a
  /// non-finite pose, angle or max range, std::length_error past options.max_cells.
  void Insert(const Eigen::Vector2d& p_W_origin, double yaw_W_rad, double angle_min_rad,
              double angle_step_rad, const std::vector<double>& ranges_m, double max_range_m);

  /// Log-odds of `cell`, clamped to [min_log_odds, max_log_odds]; 0 when never observed
  /// (outside the storage included).
  double LogOdds(const Eigen::Vector2i& cell) const;
  /// Occupancy probability of the cell holding `p_W`, 1 - 1 / (1 + exp(log-odds)).
  double Probability(const Eigen::Vector2d& p_W) const;
  /// State of the cell holding `p_W`, by the options' probability thresholds.
  CellState State(const Eigen::Vector2d& p_W) const;
  /// State of `cell`.
  CellState CellStateOf(const Eigen::Vector2i& cell) const;

  /// The cell holding `p_W`: floor(p_W / cell_m) per axis.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p_W) const;
  /// Centre of `cell` in W, metres: (cell + 0.5) cell_m.
  Eigen::Vector2d CellCenter(const Eigen::Vector2i& cell) const;

  /// Cells the storage holds (observed or not); empty before the first Insert().
  const CellBox& bounds() const { return bounds_; }
  /// Cells updated at least once; empty before the first update.
  const CellBox& observed_bounds() const { return observed_; }
  /// Scans inserted so far.
  long scans() const { return scans_; }
  const OccupancyGridOptions& options() const { return options_; }

 private:
  // Grows the storage to hold `box` (plus the margin); keeps the cells' values.
  void Reserve(const CellBox& box);
  // Storage index of `cell`, which must be within bounds_.
  size_t Index(const Eigen::Vector2i& cell) const;
  // Adds `delta` to `cell` unless it was already updated in this scan.
  void Update(const Eigen::Vector2i& cell, double delta);
  // Calls Update(cell, miss) for the cells the segment a -> b (metres) crosses, the cell of
  // b excluded.
  void TraceMisses(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

  OccupancyGridOptions options_;
  CellBox bounds_;
  CellBox observed_;
  std::vector<double> log_odds_;  // row-major: (j - min.y) rows of (i - min.x)
  std::vector<uint32_t> stamp_;   // scan number of each cell's last update
  uint32_t stamp_now_ = 0;
  long scans_ = 0;
};

}  // namespace mjr::mapping
