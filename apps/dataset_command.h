#pragma once
// `mjrescue dataset merge PART... --out DIR` and `mjrescue dataset stats DIR [--sheet PNG]`.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `dataset` subcommand group; the returned callable runs it (exit code).
std::function<int()> AddDatasetCommand(CLI::App& app);

}  // namespace mjr::app
