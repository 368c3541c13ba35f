#pragma once
// `mjrescue range-sweep CONFIG --out DIR [--workers N] [--quiet]`: moves a camera towards a
// victim from far to near over worlds, lightings, postures and approach angles, and writes
// P(detected | distance) of vision at each resolution and of the VictimSensor, with the
// detection time per frame, into DIR/range_sweep.{csv,json,md,png} (run/range_sweep.h).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `range-sweep` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddRangeSweepCommand(CLI::App& app);

}  // namespace mjr::app
