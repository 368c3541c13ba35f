#pragma once
// `mjrescue cascade mirror IN.xml OUT.xml`: the cascade of the mirror image (a left-profile
// cascade made a right-profile one; sensor/cascade.h MirrorCascade).

#include <CLI/CLI.hpp>

#include <functional>

namespace mjr::app {

/// Registers the `cascade` subcommand; the returned callable runs it (returns exit code).
std::function<int()> AddCascadeCommand(CLI::App& app);

}  // namespace mjr::app
