#pragma once
// `mjrescue run`: runs a scenario's robots and sensors headless to the end, writing
// DIR/log.jsonl, DIR/summary.json and the report (DIR/report.html, DIR/report.md), with a
// progress bar on stderr; checks the scenario's expectations and exits by them.

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Exit status of `mjrescue run` (docs/ci.md) when interrupted; 0 when every expectation
/// holds, 3 when one fails (run::kExitExpectationsFailed), 1 for bad input and errors, 2 for
/// bad arguments (mjrescue.cc).
constexpr int kExitInterrupted = 130;

/// Registers the `run` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddRunCommand(CLI::App& app);

}  // namespace mjr::app
