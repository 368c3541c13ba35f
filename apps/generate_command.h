#pragma once
// `mjrescue generate CONFIG.yaml --out DIR [--seed S] [--count N] [--shard K/N] [--resume]`:
// automatic labelled training data (see docs/dataset.md).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `generate` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddGenerateCommand(CLI::App& app);

}  // namespace mjr::app
