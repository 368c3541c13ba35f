#pragma once
// `mjrescue sweep SWEEP.yaml --out DIR`: runs a scenario over a grid of seeds, worlds, dust,
// camera resolutions, cascades and sensor sets in local worker processes, or writes a
// Slurm or Kubernetes job for them (--emit); `mjrescue sweep collect DIR` writes the
// combined tables and plots of what has finished (docs/sweeps.md).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `sweep` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddSweepCommand(CLI::App& app);

}  // namespace mjr::app
