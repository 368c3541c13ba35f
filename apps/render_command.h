#pragma once
// `mjrescue render`: one frame of a model with its ground-truth labels.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `render` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddRenderCommand(CLI::App& app);

}  // namespace mjr::app
