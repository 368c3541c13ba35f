#pragma once
// Quoting for /bin/sh: the command lines that sweeps hand to a shell, a Slurm batch script
// or a Kubernetes container.

#include <string>

namespace mjr {

/// `s` in single quotes for /bin/sh, each ' written as '\'' ("it's" -> 'it'\''s').
std::string ShellQuote(const std::string& s);

}  // namespace mjr
