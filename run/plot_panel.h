#pragma once
// One panel of a PLplot chart drawn into a training::MemPlot: axes, grid, labels, a line
// and markers per series, and a legend. Shared by the run module's charts (the range
// sweep's, the visibility sweep's, the sweep's).

#include <plplot/plplot.h>

#include <optional>
#include <string>
#include <vector>

namespace mjr::run {

/// Character height of the panels, a share of PLplot's default.
constexpr double kPlotCharScale = 0.75;

/// One curve; points with no value break the line.
struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<std::optional<double>> y;
  bool line = true;  ///< false: markers only (values of separate things, not a curve)
};

/// A panel in the viewport [vx0, vx1] × [vy0, vy1] (normalised page coordinates).
struct Panel {
  double vx0, vx1, vy0, vy1;
  std::string title, x_label, y_label;
  double x_min, x_max, y_min, y_max;  ///< data units (x positive when log_x)
  bool log_y = false;  ///< y values and range are log10 of the data
  PLINT legend_position = PL_POSITION_RIGHT | PL_POSITION_TOP;
  bool log_x = false;  ///< x drawn on a log10 axis (x and its range in data units)
  /// When given, a category axis: x = 0, 1, ... are named by these instead of numbers.
  std::vector<std::string> x_categories = {};
};

/// Draws `series` in the panel `p` on the current PLplot stream (a MemPlot's).
void DrawPanel(const Panel& p, const std::vector<Series>& series);

}  // namespace mjr::run
