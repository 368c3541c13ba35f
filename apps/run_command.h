#pragma once
// `mjrescue run`: runs a scenario's robots and sensors headless to the end, writing
// DIR/log.jsonl and DIR/summary.json, with a progress bar on stderr.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `run` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddRunCommand(CLI::App& app);

}  // namespace mjr::app
