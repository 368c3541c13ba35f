#pragma once
// The map image, in the style of the dissertation's Figure 6.7 (a completed map: the
// robot's path, position estimates as stars, true positions as dots). World x points to
// the right of the image and world y up (row 0 is the largest y).
//
// Colours (BGR): occupied cells (walls) black, free cells white, unknown (unexplored) mid
// grey 128. Robot paths are 2-pixel polylines, one colour per robot (PathColour, in the
// order of the robots' names). Objects take the colour of their class family
// (FamilyColour): victims (face_* families, "victim", "victim_sensor") red, hands orange,
// chairs blue, plants green, any other family purple. True positions are filled dots with
// a black rim; estimates are 5-point stars: the vision sensor's filled with a black
// outline, the VictimSensor's hollow (a 2-pixel outline in the family colour over a
// white halo, so it reads on black walls too); unconfirmed estimates at 60 % size. A
// thin dark grey line joins an estimate to the true object it was matched with. A legend
// panel to the right of the map explains all of these and holds a scale bar and the x / y
// axes.

#include <opencv2/core.hpp>
#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "mapping/occupancy_grid.h"

namespace mjr::mapping {

/// What is drawn over the grid.
struct MapDrawing {
  /// A position estimate (a track) of one of the victim sensors.
  struct Estimate {
    /// "vision" or "victim_sensor" (hollow star); any other sensor is drawn as vision (filled)
    std::string sensor;
    std::string family;  ///< class family, e.g. "face_frontal", "hand", "victim_sensor"
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< world plane, metres
    int truth = -1;          ///< index into `truth` of the matched true object, -1 = none
    bool confirmed = true;   ///< unconfirmed estimates are drawn smaller
  };
  /// A true object as the scene placed it.
  struct True {
    std::string name;    ///< e.g. "victim:3"
    std::string family;  ///< class family, as Estimate::family
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< world plane, metres
  };

  std::map<std::string, std::vector<Eigen::Vector2d>> paths;  ///< robot name -> p_W, metres
  std::vector<Estimate> estimates;
  std::vector<True> truth;
};

/// Options of the image.
struct MapImageOptions {
  /// Pixels per grid cell side, in [1, 32]: 4 px at 0.1 m cells is 40 px per metre.
  int px_per_cell = 4;
  /// Largest width or height of the map area, pixels, in [64, 20000]; a larger map is
  /// drawn at fewer pixels per metre (cells then no longer whole pixels).
  int max_size_px = 4000;
  /// Space around everything drawn (observed cells, paths, objects), metres, in [0, 100].
  double margin_m = 1.0;
  /// Show only the occupied cells' extent (with paths and objects), not every cell a
  /// no-return beam cleared: in open ground the laser's 20 m of free space would otherwise
  /// shrink the site to a corner of the image.
  bool crop_to_occupied = false;
  int star_radius_px = 10;  ///< outer radius of an estimate's star, pixels, in [2, 50]
  int dot_radius_px = 4;   ///< radius of a true position's dot, pixels, in [1, 50]
  bool legend = true;      ///< add the legend panel (with scale bar and axes) on the right
  bool show_unconfirmed = true;  ///< draw unconfirmed estimates (smaller)

  /// Throws std::invalid_argument naming the first bad field and its value.
  void Validate() const;
};

/// Where the world lies in the map area of the image (the legend panel is to its right).
struct MapView {
  double x_min_m = 0;    ///< world x of the left edge of column 0, metres
  double y_max_m = 0;    ///< world y of the top edge of row 0, metres
  double px_per_m = 40;  ///< pixels per metre
  int width_px = 0;      ///< map area size, pixels
  int height_px = 0;

  /// Image position of `p_W` in OpenCV's convention (integer coordinates are pixel
  /// centres): column (x - x_min) s - 0.5, row (y_max - y) s - 0.5, s = px_per_m.
  cv::Point2d ToPixel(const Eigen::Vector2d& p_W) const;
};

/// The map area for `grid` and `drawing`: the observed (or, with crop_to_occupied, the
/// occupied) cells, every path point and object
/// position, plus options.margin_m, widened to whole cells; a square of 2 margins around
/// the origin when there is nothing at all. Throws std::invalid_argument for bad options.
MapView MapViewOf(const OccupancyGrid& grid, const MapDrawing& drawing,
                  const MapImageOptions& options);

/// The map as an 8-bit BGR image: the map area of MapViewOf() and, when options.legend,
/// the legend panel to its right (the image is then at least as tall as the legend). The
/// same inputs give the same pixels. Throws std::invalid_argument for bad options.
cv::Mat DrawMap(const OccupancyGrid& grid, const MapDrawing& drawing,
                const MapImageOptions& options);

/// BGR colour of a class family (see the file comment).
cv::Scalar FamilyColour(const std::string& family);
/// BGR colour of the path of the `index`-th robot (0-based; the palette repeats after 6).
cv::Scalar PathColour(int index);

}  // namespace mjr::mapping
