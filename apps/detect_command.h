#pragma once
// `mjrescue detect --cascade C.xml IMAGE|DIR... [detect options] [--draw OUT_DIR] [--json]`:
// runs a cascade (ours or any OpenCV one) over images and prints what it finds, with each
// detection's score (OpenCV's level weight) and, with --edge-pruning, the share of windows
// pruned and the time it saved.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `detect` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddDetectCommand(CLI::App& app);

}  // namespace mjr::app
