// Placement without interpenetration and the floor plan, on hand-made boxes.

#include "scenes/placement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mjr::scenes {
namespace {

// A 1 m cube whose origin is at the centre of its bottom face.
Body Cube() {
  Body b;
  b.name = "box:1";
  Geom g;
  g.type = "box";
  g.size = {0.5, 0.5, 0.5};
  g.pos = Eigen::Vector3d(0, 0, 0.5);
  b.geoms.push_back(g);
  return b;
}

Aabb Box(double x0, double x1, double y0, double y1, double z0, double z1) {
  Aabb b;
  b.lo = Eigen::Vector3d(x0, y0, z0);
  b.hi = Eigen::Vector3d(x1, y1, z1);
  return b;
}

TEST(PlacerTest, KeepsGapBetweenBodies) {
  MjcfDocument doc;
  Placer p(Box(-5, 5, -5, 5, 0, 3), 0.1);
  Body a = Cube(), b = Cube(), c = Cube();
  ASSERT_TRUE(p.TryPlace(a, doc, {0, 0, 0}, 0));
  // Bounds [-0.5, 0.5]^2 x [0, 1].
  EXPECT_NEAR(p.placed()[0].lo.x(), -0.5, 1e-12);
  EXPECT_NEAR(p.placed()[0].hi.z(), 1.0, 1e-12);
  // At x = 1.05 the faces are 0.05 m apart, less than the 0.1 m gap: rejected, unchanged.
  EXPECT_FALSE(p.TryPlace(b, doc, {1.05, 0, 0}, 0));
  EXPECT_EQ(b.pos, Eigen::Vector3d::Zero());
  // At x = 1.2 they are 0.2 m apart.
  EXPECT_TRUE(p.TryPlace(b, doc, {1.2, 0, 0}, 0));
  EXPECT_EQ(p.placed().size(), 2u);
  // Leaving the site: hi.x = 4.6 + 0.5 > 5.
  EXPECT_FALSE(p.TryPlace(c, doc, {4.6, -3, 0}, 0));
  // Turned by 45 degrees the half-width is 0.5 * sqrt(2) = 0.7071: 4.35 + 0.7071 > 5.
  EXPECT_FALSE(p.TryPlace(c, doc, {4.35, -3, 0}, M_PI / 4));
  EXPECT_TRUE(p.TryPlace(c, doc, {4.25, -3, 0}, M_PI / 4));
}

TEST(PlacerTest, RespectsObstacles) {
  MjcfDocument doc;
  Placer p(Box(-5, 5, -5, 5, 0, 3), 0.1);
  p.AddObstacle(Box(2, 3, -1, 1, 0, 3));
  Body a = Cube();
  EXPECT_FALSE(p.TryPlace(a, doc, {1.45, 0, 0}, 0));  // 0.05 m from the wall
  EXPECT_FALSE(p.TryPlace(a, doc, {2.5, 0, 0}, 0));   // inside it
  EXPECT_TRUE(p.TryPlace(a, doc, {1.35, 0, 0}, 0));   // 0.15 m from it
  // ForcePlace records the box even when it does not fit, and says so.
  Body b = Cube();
  EXPECT_FALSE(p.ForcePlace(b, doc, {1.4, 0.5, 0}, 0));
  EXPECT_EQ(p.placed().size(), 2u);
}

TEST(PlacerTest, RandomPlacementIsDeterministicAndClear) {
  MjcfDocument doc;
  auto run = [&](uint64_t seed) {
    Placer p(Box(-3, 3, -3, 3, 0, 3), 0.05);
    Rng rng(seed);
    for (int i = 0; i < 12; ++i) {
      Body b = Cube();
      p.PlaceRandomly(b, doc, Box(-3, 3, -3, 3, 0, 3), rng, 50);
    }
    return p.placed();
  };
  const auto a = run(3), b = run(3);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 4u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].lo, b[i].lo);
  EXPECT_TRUE(FindIntersections(a).empty());
}

TEST(FloorPlanTest, RasterisesBoxesInTheHeightBand) {
  // 1 m x 1 m at 0.1 m: 10 x 10 cells.
  const std::vector<Aabb> boxes = {
      Box(0.25, 0.45, 0.05, 0.15, 0, 1),  // cells i 2..4, j 0..1: 6 cells
      Box(0.6, 0.9, 0.6, 0.9, 1.5, 2.0),  // above the band: ignored
      Box(0.6, 0.9, 0.1, 0.3, 0, 0.01),   // a floor marking: ignored
  };
  const FloorPlan f = RasteriseFloor(Box(0, 1, 0, 1, 0, 3), boxes, 0.1);
  ASSERT_EQ(f.nx, 10);
  ASSERT_EQ(f.ny, 10);
  int occupied = 0;
  for (uint8_t v : f.occupied) occupied += v;
  EXPECT_EQ(occupied, 6);
  EXPECT_TRUE(f.Occupied(2, 0));
  EXPECT_TRUE(f.Occupied(4, 1));
  EXPECT_FALSE(f.Occupied(5, 1));
  EXPECT_TRUE(f.Occupied(-1, 0));  // outside
  EXPECT_NEAR(f.FreeFraction(), 0.94, 1e-12);
  EXPECT_TRUE(f.IsFree(0.75, 0.75, 0.1));
  EXPECT_FALSE(f.IsFree(0.35, 0.1, 0.0));
  // Disc of 0.1 m around (0.35, 0.25) reaches y = 0.15 < 0.2 (top of row 1): blocked.
  EXPECT_FALSE(f.IsFree(0.35, 0.25, 0.1));
  // Around (0.35, 0.32) it stays 0.12 m from row 1: free.
  EXPECT_TRUE(f.IsFree(0.35, 0.32, 0.1));
  // Near the edge the disc leaves the grid.
  EXPECT_FALSE(f.IsFree(0.05, 0.5, 0.1));
}

TEST(FindIntersectionsTest, ListsOverlappingPairs) {
  const std::vector<Aabb> boxes = {Box(0, 1, 0, 1, 0, 1), Box(0.9, 2, 0, 1, 0, 1),
                                   Box(1, 2, 2, 3, 0, 1), Box(1.2, 1.8, 2.2, 2.8, 0.2, 0.8)};
  const auto pairs = FindIntersections(boxes);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(0, 1));
  EXPECT_EQ(pairs[1], std::make_pair(2, 3));
  // With 0.2 m tolerance the 0.1 m overlap of boxes 0 and 1 no longer counts.
  EXPECT_EQ(FindIntersections(boxes, 0.2).size(), 1u);
}

}  // namespace
}  // namespace mjr::scenes
