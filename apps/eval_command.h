#pragma once
// `mjrescue eval --cascade C.xml [--cascade D.xml ...] --data DIR --class C --out REPORT
// [detect options]`: scores cascades on a generated dataset (training/eval/evaluate.h) and
// writes REPORT/metrics.json, metrics.md, metrics.csv, roc.csv and the plots (one folder
// per cascade and a comparison table when several are given).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `eval` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddEvalCommand(CLI::App& app);

}  // namespace mjr::app
