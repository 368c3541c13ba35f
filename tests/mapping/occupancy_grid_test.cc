#include "mapping/occupancy_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mjr::mapping {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;

// A square room of inner half-side h around a scanner at `c`: 360 beams, one per degree
// from 0, each read by hand as the distance to the nearest wall along it,
// h / max(|cos a|, |sin a|).
std::vector<double> SquareRoomRanges(double h) {
  std::vector<double> r;
  for (int i = 0; i < 360; ++i) {
    const double a = i * kDeg;
    r.push_back(h / std::max(std::abs(std::cos(a)), std::abs(std::sin(a))));
  }
  return r;
}

// The scanner sits at the centre of cell (0, 0) of 0.1 m cells, so that walls 2 m away
// run through the middle of cells +-20 and no return lands on a cell boundary.
const Eigen::Vector2d kCentre(0.05, 0.05);

TEST(OccupancyGridTest, SquareRoomWallsAreOccupiedInsideFreeOutsideUnknown) {
  OccupancyGrid grid;
  grid.Insert(kCentre, 0.0, 0.0, 1 * kDeg, SquareRoomRanges(2.0), 10.0);
  EXPECT_EQ(grid.scans(), 1);
  for (int i = -25; i <= 25; ++i) {
    for (int j = -25; j <= 25; ++j) {
      const Eigen::Vector2i cell(i, j);
      const Eigen::Vector2d p = grid.CellCenter(cell);
      const int ring = std::max(std::abs(i), std::abs(j));
      if (ring == 20) {
        // Every wall cell is struck once (beam spacing at <= 2.83 m is < 0.05 m).
        EXPECT_DOUBLE_EQ(grid.LogOdds(cell), 0.85) << i << "," << j;
        EXPECT_EQ(grid.State(p), CellState::kOccupied) << i << "," << j;
      } else if (ring < 20) {
        // Crossed by at least one beam, updated once per scan.
        EXPECT_DOUBLE_EQ(grid.LogOdds(cell), -0.4) << i << "," << j;
        EXPECT_EQ(grid.State(p), CellState::kFree) << i << "," << j;
      } else {
        EXPECT_EQ(grid.LogOdds(cell), 0.0) << i << "," << j;
        EXPECT_EQ(grid.State(p), CellState::kUnknown) << i << "," << j;
      }
    }
  }
  // One hit: p = 1 - 1 / (1 + e^0.85) = 0.7006; one miss: 1 - 1 / (1 + e^-0.4) = 0.4013.
  EXPECT_NEAR(grid.Probability({2.05, 0.05}), 0.7006, 1e-4);
  EXPECT_NEAR(grid.Probability(kCentre), 0.4013, 1e-4);
  EXPECT_DOUBLE_EQ(grid.Probability({5.0, 5.0}), 0.5);
  // Observed: exactly the room; the storage adds the 2 m margin (20 cells) around it.
  EXPECT_EQ(grid.observed_bounds().min, Eigen::Vector2i(-20, -20));
  EXPECT_EQ(grid.observed_bounds().max, Eigen::Vector2i(20, 20));
  EXPECT_EQ(grid.bounds().min, Eigen::Vector2i(-40, -40));
  EXPECT_EQ(grid.bounds().max, Eigen::Vector2i(40, 40));
}

TEST(OccupancyGridTest, RepeatedScansClampTheLogOdds) {
  OccupancyGrid grid;
  for (int k = 0; k < 20; ++k) grid.Insert(kCentre, 0.0, 0.0, 1 * kDeg, SquareRoomRanges(2.0), 10);
  // 20 x 0.85 = 17 and 20 x -0.4 = -8, clamped to [-4, 4].
  EXPECT_DOUBLE_EQ(grid.LogOdds({20, 3}), 4.0);
  EXPECT_DOUBLE_EQ(grid.LogOdds({-20, -20}), 4.0);
  EXPECT_DOUBLE_EQ(grid.LogOdds({0, 0}), -4.0);
  EXPECT_DOUBLE_EQ(grid.LogOdds({-19, 7}), -4.0);
  // A tighter clamp: five misses of -0.4 stop at -1.
  OccupancyGridOptions o;
  o.min_log_odds = -1.0;
  OccupancyGrid small(o);
  for (int k = 0; k < 5; ++k) small.Insert(kCentre, 0.0, 0.0, 0.0, {0.5}, 10);
  EXPECT_DOUBLE_EQ(small.LogOdds({2, 0}), -1.0);
}

TEST(OccupancyGridTest, MaxRangeBeamsMarkFreeSpaceButNoHit) {
  OccupancyGrid grid;
  // Open space: every beam reads the 1 m maximum (no return), and one beam beyond it.
  std::vector<double> ranges(360, 1.0);
  ranges[90] = 5.0;
  grid.Insert(kCentre, 0.0, 0.0, 1 * kDeg, ranges, 1.0);
  const CellBox& b = grid.bounds();
  for (int j = b.min.y(); j <= b.max.y(); ++j) {
    for (int i = b.min.x(); i <= b.max.x(); ++i) {
      EXPECT_LE(grid.LogOdds({i, j}), 0.0) << i << "," << j;
    }
  }
  // Cells well within 1 m are free; cells wholly beyond 1 m stay unknown (the 5 m beam
  // counts as no return at 1 m): (0, 11) starts 1.05 m away, (8, 8) 1.06 m.
  EXPECT_EQ(grid.State({0.75, 0.05}), CellState::kFree);
  EXPECT_EQ(grid.State({0.05, 0.85}), CellState::kFree);
  EXPECT_EQ(grid.State({1.25, 0.05}), CellState::kUnknown);
  EXPECT_EQ(grid.State({0.05, 1.15}), CellState::kUnknown);
  EXPECT_EQ(grid.State({0.85, 0.85}), CellState::kUnknown);
  EXPECT_EQ(grid.State({0.05, 2.05}), CellState::kUnknown);
}

TEST(OccupancyGridTest, OneBeamCrossesTheCellsDerivedByHand) {
  // From (0.05, 0.05) to (0.35, 0.25): in cell units (0.5, 0.5) -> (3.5, 2.5), dx = 3,
  // dy = 2. The segment crosses x = 1, 2, 3 at t = 1/6, 1/2, 5/6 and y = 1, 2 at t = 1/4,
  // 3/4, so it visits (0,0) (1,0) (1,1) (2,1) (2,2) and ends in (3,2).
  OccupancyGrid grid;
  const Eigen::Vector2d d(0.3, 0.2);
  grid.Insert(kCentre, std::atan2(d.y(), d.x()), 0.0, 0.0, {d.norm()}, 10);
  for (const Eigen::Vector2i& c : {Eigen::Vector2i(0, 0), Eigen::Vector2i(1, 0),
                                  Eigen::Vector2i(1, 1), Eigen::Vector2i(2, 1),
                                  Eigen::Vector2i(2, 2)}) {
    EXPECT_DOUBLE_EQ(grid.LogOdds(c), -0.4) << c.transpose();
  }
  EXPECT_DOUBLE_EQ(grid.LogOdds({3, 2}), 0.85);
  for (const Eigen::Vector2i& c : {Eigen::Vector2i(0, 1), Eigen::Vector2i(2, 0),
                                  Eigen::Vector2i(3, 1), Eigen::Vector2i(3, 0),
                                  Eigen::Vector2i(4, 2), Eigen::Vector2i(0, 2)}) {
    EXPECT_EQ(grid.LogOdds(c), 0.0) << c.transpose();
  }
  EXPECT_EQ(grid.observed_bounds().min, Eigen::Vector2i(0, 0));
  EXPECT_EQ(grid.observed_bounds().max, Eigen::Vector2i(3, 2));
}

TEST(OccupancyGridTest, EachCellIsUpdatedOnceAScanAndHitsWin) {
  // Two beams straight ahead: one ends in cell 3, the other crosses it on its way to 6.
  OccupancyGrid grid;
  grid.Insert(kCentre, 0.0, 0.0, 0.0, {0.3, 0.6}, 10);
  EXPECT_DOUBLE_EQ(grid.LogOdds({3, 0}), 0.85);  // not 0.85 - 0.4
  EXPECT_DOUBLE_EQ(grid.LogOdds({6, 0}), 0.85);
  for (int i : {0, 1, 2, 4, 5}) EXPECT_DOUBLE_EQ(grid.LogOdds({i, 0}), -0.4) << i;  // once
  EXPECT_EQ(grid.LogOdds({7, 0}), 0.0);
  // The beam order does not matter.
  OccupancyGrid reversed;
  reversed.Insert(kCentre, 0.0, 0.0, 0.0, {0.6, 0.3}, 10);
  for (int i = 0; i <= 7; ++i) EXPECT_EQ(reversed.LogOdds({i, 0}), grid.LogOdds({i, 0})) << i;
}

TEST(OccupancyGridTest, IgnoresBadBeamsAndRejectsBadPoses) {
  OccupancyGrid grid;
  grid.Insert(kCentre, 0.0, 0.0, 0.0, {-1.0, NAN, INFINITY}, 10);
  EXPECT_TRUE(grid.observed_bounds().empty());
  EXPECT_THROW(grid.Insert({NAN, 0}, 0, 0, 0, {1.0}, 10), std::invalid_argument);
  EXPECT_THROW(grid.Insert(kCentre, INFINITY, 0, 0, {1.0}, 10), std::invalid_argument);
  EXPECT_THROW(grid.Insert(kCentre, 0, 0, 0, {1.0}, -1), std::invalid_argument);
  OccupancyGridOptions o;
  o.max_cells = 100;
  OccupancyGrid tiny(o);
  try {
    tiny.Insert(kCentre, 0, 0, 0, {5.0}, 10);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_cells (100)"));
  }
}

TEST(OccupancyGridTest, GrowingKeepsTheCellsSeenBefore) {
  OccupancyGridOptions o;
  o.margin_m = 0;
  OccupancyGrid grid(o);
  grid.Insert(kCentre, 0.0, 0.0, 0.0, {0.3}, 10);
  EXPECT_EQ(grid.bounds().min, Eigen::Vector2i(0, 0));
  EXPECT_EQ(grid.bounds().max, Eigen::Vector2i(3, 0));
  // A scan far away, down and to the left, grows the storage on both axes.
  grid.Insert({-4.95, -2.95}, M_PI / 2, 0.0, 0.0, {0.5}, 10);
  EXPECT_EQ(grid.bounds().min, Eigen::Vector2i(-50, -30));
  EXPECT_EQ(grid.bounds().max, Eigen::Vector2i(3, 0));
  EXPECT_DOUBLE_EQ(grid.LogOdds({3, 0}), 0.85);
  EXPECT_DOUBLE_EQ(grid.LogOdds({1, 0}), -0.4);
  EXPECT_DOUBLE_EQ(grid.LogOdds({-50, -25}), 0.85);
  EXPECT_DOUBLE_EQ(grid.LogOdds({-50, -27}), -0.4);
  EXPECT_EQ(grid.LogOdds({-49, -25}), 0.0);
}

TEST(OccupancyGridTest, CellAndWorldConversionByHand) {
  OccupancyGrid grid;  // 0.1 m cells: cell (i, j) covers [0.1 i, 0.1 (i + 1))
  EXPECT_EQ(grid.CellOf({0.05, 0.05}), Eigen::Vector2i(0, 0));
  EXPECT_EQ(grid.CellOf({0.25, -0.25}), Eigen::Vector2i(2, -3));
  EXPECT_EQ(grid.CellOf({-0.01, 12.34}), Eigen::Vector2i(-1, 123));
  EXPECT_TRUE(grid.CellCenter({2, -3}).isApprox(Eigen::Vector2d(0.25, -0.25)));
  EXPECT_TRUE(grid.CellCenter({-1, 0}).isApprox(Eigen::Vector2d(-0.05, 0.05)));
  OccupancyGridOptions o;
  o.cell_m = 0.05;
  OccupancyGrid fine(o);
  EXPECT_EQ(fine.CellOf({0.26, -0.26}), Eigen::Vector2i(5, -6));
  EXPECT_TRUE(fine.CellCenter({5, -6}).isApprox(Eigen::Vector2d(0.275, -0.275)));
}

TEST(OccupancyGridTest, InvalidOptionsThrowNamingTheField) {
  const auto message = [](const OccupancyGridOptions& o) -> std::string {
    try {
      OccupancyGrid grid(o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  OccupancyGridOptions o;
  o.cell_m = 0.001;
  EXPECT_THAT(message(o), HasSubstr("cell_m (0.001) must be within [0.01, 1]"));
  o = {};
  o.hit_log_odds = -1;
  EXPECT_THAT(message(o), HasSubstr("hit_log_odds (-1)"));
  o = {};
  o.miss_log_odds = 0.5;
  EXPECT_THAT(message(o), HasSubstr("miss_log_odds (0.5)"));
  o = {};
  o.max_log_odds = NAN;
  EXPECT_THAT(message(o), HasSubstr("max_log_odds"));
  o = {};
  o.min_log_odds = 1;
  EXPECT_THAT(message(o), HasSubstr("min_log_odds (1)"));
  o = {};
  o.free_probability = 0.7;
  EXPECT_THAT(message(o), HasSubstr("free_probability (0.7)"));
  o = {};
  o.occupied_probability = 0.3;
  EXPECT_THAT(message(o), HasSubstr("occupied_probability (0.3)"));
  o = {};
  o.margin_m = -1;
  EXPECT_THAT(message(o), HasSubstr("margin_m (-1)"));
  o = {};
  o.max_cells = 0;
  EXPECT_THAT(message(o), HasSubstr("max_cells (0)"));
  EXPECT_EQ(message(OccupancyGridOptions{}), "");
}

}  // namespace
}  // namespace mjr::mapping
