#pragma once
// `mjrescue train (--data DIR --class C | --vec pos.vec --bg bg.txt) --out RUN_DIR [options]`:
// a Haar cascade trained into RUN_DIR, resuming after its last finished stage (see
// training/cascade/train_run.h and docs/training.md).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `train` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddTrainCommand(CLI::App& app);

}  // namespace mjr::app
