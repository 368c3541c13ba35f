#include "apps/detect_options.h"

#include <sstream>
#include <stdexcept>

namespace mjr::app {

sensor::DetectOptions DetectFlags::Options() const {
  sensor::DetectOptions o;
  o.scale_factor = scale_factor;
  o.min_neighbors = min_neighbors;
  if (min_size < 0) throw std::invalid_argument("--min-size " + std::to_string(min_size) + " must be >= 0");
  if (max_size < 0) throw std::invalid_argument("--max-size " + std::to_string(max_size) + " must be >= 0");
  o.min_size = {min_size, min_size};
  o.max_size = {max_size, max_size};
  o.edges.enabled = edge_pruning;
  char comma = 0;
  std::istringstream in(canny);
  if (!(in >> o.edges.canny_low >> comma >> o.edges.canny_high) || comma != ',' || !in.eof())
    throw std::invalid_argument("--canny '" + canny + "' must be LOW,HIGH, e.g. 50,150");
  o.edges.min_density = min_edge_density;
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    // The check names the option's field; the flags are what the user typed.
    throw std::invalid_argument(std::string("detect options: ") + e.what());
  }
  return o;
}

void AddDetectFlags(CLI::App* cmd, DetectFlags* f) {
  cmd->add_option("--scale-factor", f->scale_factor, "Ratio of consecutive scan scales (> 1)")
      ->capture_default_str();
  cmd->add_option("--min-neighbors", f->min_neighbors,
                  "Report clusters of more than this many windows (0: every window)")
      ->capture_default_str();
  cmd->add_option("--min-size", f->min_size, "Smallest window side, pixels (0: none)")
      ->capture_default_str();
  cmd->add_option("--max-size", f->max_size, "Largest window side, pixels (0: the image)")
      ->capture_default_str();
  cmd->add_flag("--edge-pruning", f->edge_pruning,
                "Skip windows with too few Canny edges before the cascade runs");
  cmd->add_option("--canny", f->canny, "Canny hysteresis thresholds LOW,HIGH for edge pruning")
      ->capture_default_str();
  cmd->add_option("--min-edge-density", f->min_edge_density,
                  "Share of a window's pixels that must be edges, for edge pruning")
      ->capture_default_str();
}

}  // namespace mjr::app
