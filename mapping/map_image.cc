#include "mapping/map_image.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

#include "common/option_error.h"

namespace mjr::mapping {
namespace {

const cv::Scalar kWall(0, 0, 0);
const cv::Scalar kFree(255, 255, 255);
const cv::Scalar kUnknown(128, 128, 128);
const cv::Scalar kPanel(240, 240, 240);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kMatchLine(70, 70, 70);
const cv::Scalar kWhite(255, 255, 255);

constexpr int kShift = 4;  // fractional bits of the drawing coordinates
constexpr double kOne = 1 << kShift;
constexpr int kPanelWidth = 240;
constexpr int kRow = 20;  // legend row height, pixels
constexpr int kPad = 10;
constexpr double kUnconfirmedScale = 0.6;

cv::Point Fixed(const cv::Point2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x * kOne)),
                   static_cast<int>(std::lround(p.y * kOne)));
}

// The legend's name of a family's colour class.
std::string ColourClass(const std::string& family) {
  if (family.rfind("face", 0) == 0 || family == "victim" || family == "victim_sensor") {
    return "victim";
  }
  if (family == "hand" || family == "chair" || family == "plant") return family;
  return family.empty() ? "other" : family;
}

// The 10 corners of a 5-point star around `c` (pixels), first point up.
std::vector<cv::Point> Star(const cv::Point2d& c, double radius_px) {
  std::vector<cv::Point> pts;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 == 0 ? radius_px : 0.4 * radius_px;
    const double a = -M_PI / 2 + k * M_PI / 5;
    pts.push_back(Fixed({c.x + r * std::cos(a), c.y + r * std::sin(a)}));
  }
  return pts;
}

void DrawStar(cv::Mat& img, const cv::Point2d& c, double radius_px, const cv::Scalar& colour,
              bool filled) {
  const std::vector<std::vector<cv::Point>> star = {Star(c, radius_px)};
  if (filled) {
    cv::fillPoly(img, star, colour, cv::LINE_AA, kShift);
    cv::polylines(img, star, true, kInk, 1, cv::LINE_AA, kShift);
  } else {
    cv::polylines(img, star, true, kWhite, 4, cv::LINE_AA, kShift);
    cv::polylines(img, star, true, colour, 2, cv::LINE_AA, kShift);
  }
}

void DrawDot(cv::Mat& img, const cv::Point2d& c, int radius_px, const cv::Scalar& colour) {
  cv::circle(img, Fixed(c), static_cast<int>((radius_px + 1) * kOne), kInk, cv::FILLED,
             cv::LINE_AA, kShift);
  cv::circle(img, Fixed(c), static_cast<int>(radius_px * kOne), colour, cv::FILLED, cv::LINE_AA,
             kShift);
}

void Text(cv::Mat& img, const std::string& s, int x, int y) {
  cv::putText(img, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
}

// The legend panel from column x0: the grid's colours, the paths, the markers, the colour
// of every class present, a scale bar and the axes.
void DrawLegend(cv::Mat& img, int x0, const MapDrawing& drawing, const MapView& view,
                bool any_unconfirmed) {
  cv::line(img, {x0, 0}, {x0, img.rows - 1}, kInk, 1);
  const int xs = x0 + kPad, xt = x0 + kPad + 34;
  int y = kPad + kRow / 2;
  const auto swatch = [&](const cv::Scalar& c, const std::string& label) {
    cv::rectangle(img, {xs, y - 6}, {xs + 24, y + 6}, c, cv::FILLED);
    cv::rectangle(img, {xs, y - 6}, {xs + 24, y + 6}, kInk, 1);
    Text(img, label, xt, y + 5);
    y += kRow;
  };
  swatch(kWall, "wall (occupied)");
  swatch(kFree, "free");
  swatch(kUnknown, "unexplored");
  int index = 0;
  for (const auto& [robot, path] : drawing.paths) {
    cv::line(img, {xs, y}, {xs + 24, y}, PathColour(index++), 2, cv::LINE_AA);
    Text(img, "path " + robot, xt, y + 5);
    y += kRow;
  }
  const cv::Scalar neutral(160, 160, 160);
  DrawStar(img, {xs + 12.0, static_cast<double>(y)}, 8, neutral, true);
  Text(img, "estimate, vision", xt, y + 5);
  y += kRow;
  DrawStar(img, {xs + 12.0, static_cast<double>(y)}, 8, neutral, false);
  Text(img, "estimate, victim sensor", xt, y + 5);
  y += kRow;
  if (any_unconfirmed) {
    DrawStar(img, {xs + 12.0, static_cast<double>(y)}, 8 * kUnconfirmedScale, neutral, true);
    Text(img, "unconfirmed (small)", xt, y + 5);
    y += kRow;
  }
  DrawDot(img, {xs + 12.0, static_cast<double>(y)}, 4, neutral);
  Text(img, "true position", xt, y + 5);
  y += kRow;
  cv::line(img, {xs, y}, {xs + 24, y}, kMatchLine, 1, cv::LINE_AA);
  Text(img, "estimate to its match", xt, y + 5);
  y += kRow;

  // The colour classes present, the named ones first.
  std::set<std::string> present;
  for (const auto& e : drawing.estimates) present.insert(ColourClass(e.family));
  for (const auto& t : drawing.truth) present.insert(ColourClass(t.family));
  std::vector<std::string> classes;
  for (const char* c : {"victim", "hand", "chair", "plant"}) {
    if (present.erase(c)) classes.push_back(c);
  }
  classes.insert(classes.end(), present.begin(), present.end());
  for (const std::string& c : classes) {
    swatch(FamilyColour(c == "victim" ? "face_frontal" : c), c);
  }

  // Scale bar: the longest of 1-2-5 steps that fits 150 pixels.
  double bar_m = 0.1;
  for (double m : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    if (m * view.px_per_m <= 150) bar_m = m;
  }
  const int bar_px = std::max(1, static_cast<int>(std::lround(bar_m * view.px_per_m)));
  y += kRow / 2;
  cv::rectangle(img, {xs, y - 3}, {xs + bar_px, y + 3}, kInk, cv::FILLED);
  char label[32];
  std::snprintf(label, sizeof label, bar_m < 1 ? "%.1f m" : "%.0f m", bar_m);
  Text(img, label, xs + bar_px + 6, y + 5);
  y += kRow + kRow / 2;

  // Axes: x to the right, y up.
  const cv::Point o(xs + 6, y + 24);
  cv::arrowedLine(img, o, {o.x + 30, o.y}, kInk, 1, cv::LINE_AA, 0, 0.25);
  cv::arrowedLine(img, o, {o.x, o.y - 30}, kInk, 1, cv::LINE_AA, 0, 0.25);
  Text(img, "x", o.x + 34, o.y + 4);
  Text(img, "y", o.x - 3, o.y - 34);
}

int LegendHeight(const MapDrawing& drawing, bool any_unconfirmed) {
  std::set<std::string> classes;
  for (const auto& e : drawing.estimates) classes.insert(ColourClass(e.family));
  for (const auto& t : drawing.truth) classes.insert(ColourClass(t.family));
  const int rows = 3 + static_cast<int>(drawing.paths.size()) + 4 + (any_unconfirmed ? 1 : 0) +
                   static_cast<int>(classes.size());
  return kPad + rows * kRow + 2 * kRow + 60 + kPad;
}

}  // namespace

void MapImageOptions::Validate() const {
  RequireWithin("px_per_cell", px_per_cell, 1, 32);
  RequireWithin("max_size_px", max_size_px, 64, 20000);
  RequireWithin("margin_m", margin_m, 0, 100);
  RequireWithin("star_radius_px", star_radius_px, 2, 50);
  RequireWithin("dot_radius_px", dot_radius_px, 1, 50);
}

cv::Point2d MapView::ToPixel(const Eigen::Vector2d& p_W) const {
  return {(p_W.x() - x_min_m) * px_per_m - 0.5, (y_max_m - p_W.y()) * px_per_m - 0.5};
}

cv::Scalar FamilyColour(const std::string& family) {
  const std::string c = ColourClass(family);
  if (c == "victim") return {0, 0, 220};
  if (c == "hand") return {0, 140, 255};
  if (c == "chair") return {220, 90, 0};
  if (c == "plant") return {0, 160, 0};
  return {160, 0, 160};
}

cv::Scalar PathColour(int index) {
  static const cv::Scalar kPalette[] = {{150, 150, 0},  {190, 0, 190},  {0, 150, 170},
                                        {30, 80, 140},  {150, 120, 255}, {110, 70, 40}};
  const int n = static_cast<int>(std::size(kPalette));
  return kPalette[((index % n) + n) % n];
}

MapView MapViewOf(const OccupancyGrid& grid, const MapDrawing& drawing,
                  const MapImageOptions& options) {
  options.Validate();
  const double c = grid.options().cell_m;
  // Everything to show, in metres.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo(kInf, kInf), hi(-kInf, -kInf);
  const auto add = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  CellBox seen = grid.observed_bounds();
  if (options.crop_to_occupied && !seen.empty()) {
    CellBox occupied;
    for (int j = seen.min.y(); j <= seen.max.y(); ++j) {
      for (int i = seen.min.x(); i <= seen.max.x(); ++i) {
        if (grid.CellStateOf({i, j}) == CellState::kOccupied) occupied.Extend({i, j});
      }
    }
    seen = occupied;
  }
  if (!seen.empty()) {
    add(seen.min.cast<double>() * c);
    add((seen.max.cast<double>() + Eigen::Vector2d(1, 1)) * c);
  }
  for (const auto& [robot, path] : drawing.paths) {
    for (const Eigen::Vector2d& p : path) add(p);
  }
  for (const auto& e : drawing.estimates) add(e.p_W);
  for (const auto& t : drawing.truth) add(t.p_W);
  if (!(lo.x() <= hi.x())) lo = hi = Eigen::Vector2d::Zero();
  // Widened by the margin to whole cells (a bound within 1e-9 cells of a cell edge is on it).
  const auto down = [c](double m) { return static_cast<int>(std::floor(m / c + 1e-9)); };
  const auto up = [c](double m) { return static_cast<int>(std::ceil(m / c - 1e-9)); };
  const Eigen::Vector2i i_lo(down(lo.x() - options.margin_m), down(lo.y() - options.margin_m));
  const Eigen::Vector2i i_hi(up(hi.x() + options.margin_m), up(hi.y() + options.margin_m));
  const Eigen::Vector2i cells = (i_hi - i_lo).cwiseMax(Eigen::Vector2i(1, 1));
  MapView v;
  v.x_min_m = i_lo.x() * c;
  v.y_max_m = (i_lo.y() + cells.y()) * c;
  v.px_per_m = options.px_per_cell / c;
  v.width_px = cells.x() * options.px_per_cell;
  v.height_px = cells.y() * options.px_per_cell;
  const int larger = std::max(v.width_px, v.height_px);
  if (larger > options.max_size_px) {
    const double f = static_cast<double>(options.max_size_px) / larger;
    v.px_per_m *= f;
    v.width_px = std::max(1, static_cast<int>(std::floor(v.width_px * f)));
    v.height_px = std::max(1, static_cast<int>(std::floor(v.height_px * f)));
  }
  return v;
}

cv::Mat DrawMap(const OccupancyGrid& grid, const MapDrawing& drawing,
                const MapImageOptions& options) {
  const MapView view = MapViewOf(grid, drawing, options);
  bool any_unconfirmed = false;
  for (const auto& e : drawing.estimates) any_unconfirmed |= !e.confirmed;
  any_unconfirmed &= options.show_unconfirmed;
  const int legend_w = options.legend ? kPanelWidth : 0;
  const int rows =
      std::max(view.height_px, options.legend ? LegendHeight(drawing, any_unconfirmed) : 0);
  cv::Mat img(rows, view.width_px + legend_w, CV_8UC3, kPanel);

  // Grid: each pixel takes the state of the cell under its centre.
  const double c = grid.options().cell_m;
  const auto cell_of = [&](double m) { return static_cast<int>(std::floor(m / c)); };
  std::vector<int> column_cell(view.width_px);
  for (int u = 0; u < view.width_px; ++u) {
    column_cell[u] = cell_of(view.x_min_m + (u + 0.5) / view.px_per_m);
  }
  const cv::Vec3b wall_px(0, 0, 0), free_px(255, 255, 255), unknown_px(128, 128, 128);
  for (int r = 0; r < view.height_px; ++r) {
    const int j = cell_of(view.y_max_m - (r + 0.5) / view.px_per_m);
    cv::Vec3b* row = img.ptr<cv::Vec3b>(r);
    for (int u = 0; u < view.width_px; ++u) {
      switch (grid.CellStateOf({column_cell[u], j})) {
        case CellState::kOccupied: row[u] = wall_px; break;
        case CellState::kFree: row[u] = free_px; break;
        case CellState::kUnknown: row[u] = unknown_px; break;
      }
    }
  }

  // Overlays, clipped to the map area.
  cv::Mat map = img(cv::Rect(0, 0, view.width_px, view.height_px));
  int index = 0;
  for (const auto& [robot, path] : drawing.paths) {
    std::vector<cv::Point> pts;
    for (const Eigen::Vector2d& p : path) pts.push_back(Fixed(view.ToPixel(p)));
    const cv::Scalar colour = PathColour(index++);
    if (pts.size() == 1) {
      cv::circle(map, pts[0], static_cast<int>(2 * kOne), colour, cv::FILLED, cv::LINE_AA, kShift);
    } else if (pts.size() > 1) {
      cv::polylines(map, std::vector<std::vector<cv::Point>>{pts}, false, colour, 2, cv::LINE_AA,
                    kShift);
    }
  }
  const auto shown = [&](const MapDrawing::Estimate& e) {
    return e.confirmed || options.show_unconfirmed;
  };
  for (const auto& e : drawing.estimates) {
    if (!shown(e) || e.truth < 0 || e.truth >= static_cast<int>(drawing.truth.size())) continue;
    cv::line(map, Fixed(view.ToPixel(e.p_W)), Fixed(view.ToPixel(drawing.truth[e.truth].p_W)),
             kMatchLine, 1, cv::LINE_AA, kShift);
  }
  for (const auto& t : drawing.truth) {
    DrawDot(map, view.ToPixel(t.p_W), options.dot_radius_px, FamilyColour(t.family));
  }
  for (const auto& e : drawing.estimates) {
    if (!shown(e)) continue;
    const double radius = options.star_radius_px * (e.confirmed ? 1.0 : kUnconfirmedScale);
    DrawStar(map, view.ToPixel(e.p_W), radius, FamilyColour(e.family), e.sensor != "victim_sensor");
  }
  if (options.legend) DrawLegend(img, view.width_px, drawing, view, any_unconfirmed);
  return img;
}

}  // namespace mjr::mapping
