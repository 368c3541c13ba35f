#pragma once
// The detector options shared by `mjrescue detect` and `mjrescue eval`: the same flags, the
// same defaults (the dissertation's: scale factor 1.2, 3 neighbours, 20-pixel windows) and
// the same checks.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "sensor/cascade_detector.h"

namespace mjr::app {

/// The flags' values as given.
struct DetectFlags {
  double scale_factor = 1.2;
  int min_neighbors = 3;
  int min_size = 20;  ///< pixels, square; 0 = none
  int max_size = 0;   ///< pixels, square; 0 = the image
  bool edge_pruning = false;
  std::string canny = "50,150";
  double min_edge_density = 0.05;

  /// The detector's options. Throws std::invalid_argument naming the bad flag and value.
  sensor::DetectOptions Options() const;
};

/// Registers --scale-factor, --min-neighbors, --min-size, --max-size, --edge-pruning,
/// --canny and --min-edge-density on `cmd`.
void AddDetectFlags(CLI::App* cmd, DetectFlags* flags);

}  // namespace mjr::app
