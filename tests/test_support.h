#pragma once
// Shared test helpers: one EGL context per test process, running the mjrescue binary,
// temporary folders.

#include <filesystem>
#include <string>

#include "sim/egl_context.h"
#include "sim/renderer.h"

namespace mjr::testing {

/// The process-wide EGL context, created on first use and current on the calling thread.
EglContext& Gl();

/// Renderer options of most tests: the given size, no shadows (exact, and fast on llvmpipe).
RendererOptions NoShadows(int width = 400, int height = 300);

/// Result of running a command line.
struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `mjrescue <args>` (the binary built with the tests) and captures its output.
CommandResult RunMjrescue(const std::string& args);

/// Runs a shell command and captures stdout+stderr.
CommandResult RunShell(const std::string& command);

/// A fresh empty folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

/// Reads a whole file as bytes.
std::string ReadFile(const std::filesystem::path& p);

/// Number of regular files under `dir` (recursively); 0 if it does not exist.
int CountFiles(const std::filesystem::path& dir);

}  // namespace mjr::testing
