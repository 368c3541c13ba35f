#pragma once
// The run log: one JSON object per line, written so that the file is valid JSON lines at
// every instant. Each record is formatted completely and written with a single write()
// system call, so an interrupted or killed process (even kill -9) leaves only whole lines.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>

namespace mjr {

/// Append-only JSON-lines file. Non-copyable; closes the file on destruction.
class RunLog {
 public:
  /// Creates (or truncates) `file`. Throws OutputError naming the path.
  explicit RunLog(const std::filesystem::path& file);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  /// Writes `record` as one line. Throws OutputError if the write fails.
  void Write(const nlohmann::ordered_json& record);
  /// Writes a line that is already formatted JSON (no newline inside).
  void WriteLine(std::string line);

  size_t lines() const { return lines_; }
  size_t bytes() const { return bytes_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  size_t lines_ = 0;
  size_t bytes_ = 0;
};

/// Rounds v to a multiple of `quantum` (e.g. 1e-4 for 0.1 mm), for compact logs.
double RoundTo(double v, double quantum);

}  // namespace mjr
