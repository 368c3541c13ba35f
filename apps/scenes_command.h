#pragma once
// `mjrescue scenes list|export|preview`: the shipped world templates, exporting a world or
// scenario as a self-contained MJCF folder, and contact sheets for a person to look at.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `scenes` subcommand and its `list`, `export` and `preview` subcommands;
/// the returned callable runs the chosen one (returns the exit code, -1 when not chosen).
std::function<int()> AddScenesCommand(CLI::App& app);

}  // namespace mjr::app
