#include "mapping/map_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/png.h"

namespace mjr::mapping {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;

// A 2 m x 2 m room (walls through the middle of cells +-10) scanned from the centre of
// cell (0, 0): 360 beams read by hand as 1 / max(|cos a|, |sin a|).
OccupancyGrid Room() {
  OccupancyGrid grid;
  std::vector<double> r;
  for (int i = 0; i < 360; ++i) {
    const double a = i * kDeg;
    r.push_back(1.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a))));
  }
  grid.Insert({0.05, 0.05}, 0.0, 0.0, 1 * kDeg, r, 10.0);
  return grid;
}

MapDrawing Objects() {
  MapDrawing d;
  d.truth = {{"victim:1", "face_frontal", {0.55, 0.55}}, {"chair:1", "chair", {0.55, -0.45}}};
  // A vision estimate matched with the victim, a VictimSensor one matched with nothing.
  d.estimates = {{"vision", "face_frontal", {-0.45, -0.45}, 0, true},
                 {"victim_sensor", "victim_sensor", {-0.45, 0.55}, -1, true}};
  d.paths["r1"] = {{0.05, 0.05}, {0.05, -0.55}};
  return d;
}

cv::Vec3b At(const cv::Mat& img, const MapView& v, const Eigen::Vector2d& p_W) {
  const cv::Point2d px = v.ToPixel(p_W);
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(px.y)),
                           static_cast<int>(std::lround(px.x)));
}

cv::Vec3b Bgr(const cv::Scalar& s) {
  return cv::Vec3b(static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2]));
}

TEST(MapImageTest, ViewCoversTheObservedCellsAndObjectsWithTheMargin) {
  const OccupancyGrid grid = Room();
  MapImageOptions o;
  const MapView v = MapViewOf(grid, Objects(), o);
  // Observed cells -10..10 span [-1, 1.1] m; the 1 m margin makes [-2, 2.1] m: 41 cells of
  // 4 pixels, 40 pixels per metre.
  EXPECT_NEAR(v.x_min_m, -2.0, 1e-9);
  EXPECT_NEAR(v.y_max_m, 2.1, 1e-9);
  EXPECT_DOUBLE_EQ(v.px_per_m, 40.0);
  EXPECT_EQ(v.width_px, 164);
  EXPECT_EQ(v.height_px, 164);
  // By hand: the top-left corner is at pixel (-0.5, -0.5); 1 m right is 40 columns, 1 m up
  // 40 rows fewer.
  const cv::Point2d corner = v.ToPixel({-2.0, 2.1});
  EXPECT_NEAR(corner.x, -0.5, 1e-9);
  EXPECT_NEAR(corner.y, -0.5, 1e-9);
  const cv::Point2d a = v.ToPixel({0.0, 0.0}), b = v.ToPixel({1.0, 1.0});
  EXPECT_NEAR(b.x - a.x, 40.0, 1e-9);
  EXPECT_NEAR(b.y - a.y, -40.0, 1e-9);
  // A path far away widens the view; a tight size limit scales it down.
  MapDrawing far = Objects();
  far.paths["r2"] = {{20.0, 0.05}};
  o.max_size_px = 500;
  const MapView w = MapViewOf(grid, far, o);
  EXPECT_LE(std::max(w.width_px, w.height_px), 500);
  EXPECT_LT(w.px_per_m, 40.0);
  EXPECT_GE(w.x_min_m + w.width_px / w.px_per_m, 21.0 - 1e-6);
}

TEST(MapImageTest, CropToOccupiedLeavesOutWhatNoReturnBeamsCleared) {
  // From the centre of cell (0, 0) one beam hits at 1 m (cell (10, 0)) and one, straight
  // up, returns nothing within 20 m: observed cells reach y = 20 m, occupied only cell
  // (10, 0). Cropped with a 1 m margin: x from 1.0 - 1 to 1.1 + 1 m (cells 0..21), y from
  // 0 - 1 to 0.1 + 1 m (cells -10..11): 21 x 21 cells of 4 px.
  OccupancyGrid grid;
  grid.Insert({0.05, 0.05}, 0.0, 0.0, 90 * kDeg, {1.0, 20.0}, 20.0);
  MapImageOptions o;
  o.crop_to_occupied = true;
  const MapView v = MapViewOf(grid, MapDrawing{}, o);
  EXPECT_EQ(v.width_px, 84);
  EXPECT_EQ(v.height_px, 84);
  EXPECT_NEAR(v.x_min_m, 0.0, 1e-9);
  EXPECT_NEAR(v.y_max_m, 1.1, 1e-9);
  o.crop_to_occupied = false;
  EXPECT_GT(MapViewOf(grid, MapDrawing{}, o).height_px, 20 * 40);  // the 20 m of free cells
}

TEST(MapImageTest, PixelsShowWallsFreeUnknownAndObjects) {
  const OccupancyGrid grid = Room();
  const MapImageOptions o;
  const MapDrawing d = Objects();
  const cv::Mat img = DrawMap(grid, d, o);
  const MapView v = MapViewOf(grid, d, o);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, v.width_px + 240);  // the legend panel on the right
  EXPECT_GE(img.rows, v.height_px);
  // A wall cell (10, 3) is black, a free one (-5, 3) white, one outside the room (15, 3)
  // grey, all at their cells' centres.
  EXPECT_EQ(At(img, v, {1.05, 0.35}), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(At(img, v, {-0.45, 0.35}), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(At(img, v, {1.55, 0.35}), cv::Vec3b(128, 128, 128));
  // The four pixels of a wall cell are all black: cell (-10, 5) has its top-left pixel at
  // column (-1.0 + 2) 40 = 40, row (2.1 - 0.6) 40 = 60.
  for (int r = 60; r < 64; ++r) {
    for (int c = 40; c < 44; ++c) EXPECT_EQ(img.at<cv::Vec3b>(r, c), cv::Vec3b(0, 0, 0)) << r << c;
  }
  EXPECT_EQ(img.at<cv::Vec3b>(60, 44), cv::Vec3b(255, 255, 255));  // (-9, 5) is free
  EXPECT_EQ(img.at<cv::Vec3b>(60, 39), cv::Vec3b(128, 128, 128));  // (-11, 5) unknown
  // True positions: dots in the class colour; y up: the victim (y = 0.55) is 40 rows
  // above the chair (y = -0.45) in the same column.
  EXPECT_EQ(At(img, v, {0.55, 0.55}), Bgr(FamilyColour("face_frontal")));
  EXPECT_EQ(At(img, v, {0.55, -0.45}), Bgr(FamilyColour("chair")));
  EXPECT_EQ(Bgr(FamilyColour("face_frontal")), cv::Vec3b(0, 0, 220));
  EXPECT_EQ(Bgr(FamilyColour("chair")), cv::Vec3b(220, 90, 0));
  EXPECT_LT(v.ToPixel({0.55, 0.55}).y, v.ToPixel({0.55, -0.45}).y);
  EXPECT_NEAR(v.ToPixel({0.55, -0.45}).y - v.ToPixel({0.55, 0.55}).y, 40.0, 1e-9);
  // Estimates (10-pixel stars): the vision star is filled with its colour, the
  // VictimSensor star hollow (its centre keeps the free cell's white).
  EXPECT_EQ(At(img, v, {-0.45, -0.45}), cv::Vec3b(0, 0, 220));
  EXPECT_EQ(At(img, v, {-0.45, 0.55}), cv::Vec3b(255, 255, 255));
  // The path is drawn in the first robot's colour along its middle.
  EXPECT_EQ(At(img, v, {0.05, -0.25}), Bgr(PathColour(0)));
}

TEST(MapImageTest, SameInputGivesIdenticalPngBytes) {
  const MapImageOptions o;
  const std::string a = EncodePng(DrawMap(Room(), Objects(), o));
  const std::string b = EncodePng(DrawMap(Room(), Objects(), o));
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, b);
  MapDrawing moved = Objects();
  moved.truth[1].p_W.x() += 0.3;
  EXPECT_NE(EncodePng(DrawMap(Room(), moved, o)), a);
}

TEST(MapImageTest, EmptyMapAndNoLegend) {
  MapImageOptions o;
  o.legend = false;
  const cv::Mat img = DrawMap(OccupancyGrid(), MapDrawing(), o);
  // Nothing to show: two margins around the origin, all unknown.
  EXPECT_EQ(img.cols, 80);
  EXPECT_EQ(img.rows, 80);
  EXPECT_EQ(cv::countNonZero(img.reshape(1) != 128), 0);
}

TEST(MapImageTest, InvalidOptionsThrowNamingTheField) {
  const auto message = [](const MapImageOptions& o) -> std::string {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  MapImageOptions o;
  o.px_per_cell = 0;
  EXPECT_THAT(message(o), HasSubstr("px_per_cell (0)"));
  o = {};
  o.max_size_px = 10;
  EXPECT_THAT(message(o), HasSubstr("max_size_px (10)"));
  o = {};
  o.margin_m = -2;
  EXPECT_THAT(message(o), HasSubstr("margin_m (-2)"));
  o = {};
  o.star_radius_px = 100;
  EXPECT_THAT(message(o), HasSubstr("star_radius_px (100)"));
  EXPECT_THROW(DrawMap(OccupancyGrid(), MapDrawing(), o), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::mapping
