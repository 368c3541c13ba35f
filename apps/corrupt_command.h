#pragma once
// `mjrescue corrupt IMAGE|DIR --pipeline P.yaml --out OUT [--seed S] [--depth DEPTH]`:
// runs a corruption pipeline (sensor/corruption_pipeline.h, docs/corruptions.md) over an
// image, a frame folder (rgb.png with the renderer's depth.png) or a folder of both, and
// writes the results under OUT all or nothing.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `corrupt` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddCorruptCommand(CLI::App& app);

}  // namespace mjr::app
