#pragma once
// The run log: one JSON object per line, written so that the file is valid JSON lines at
// every instant, even after kill -9.
//
// Linux copies a write() into the page cache page by page and gives up between pages when
// the process gets SIGKILL, so one write() that crosses a page boundary can be torn. So
// each write() is kept inside one 4 KiB page: it carries the newline that ends the previous
// line followed by the new line, and when that does not fit in the rest of the page, the
// previous line is first padded with spaces (valid JSON whitespace) up to the page end.
// A kill can then only stop the file after whole lines, the last one possibly without its
// newline (which JSON lines allows). Lines of 4 KiB or more cannot fit a page; they are
// written whole but could be torn.
//
// The lines go to "<file>.partial" while the run goes; Finish() writes the final newline and
// renames it to <file>, so a file under the final name is always a whole run's log. After a
// kill the .partial file stays, readable as above, for a post-mortem (the next run into the
// same folder overwrites it); a log destroyed unfinished (an error) is removed.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>

namespace mjr {

/// Append-only JSON-lines file. Non-copyable.
class RunLog {
 public:
  /// Creates (or truncates) `file`.partial. Throws OutputError naming the path.
  explicit RunLog(const std::filesystem::path& file);
  /// Without Finish(): closes and removes the .partial file.
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  /// Writes `record` as one line. Throws OutputError if the write fails.
  void Write(const nlohmann::ordered_json& record);
  /// Writes a line that is already formatted JSON (no newline inside).
  void WriteLine(std::string line);

  /// Ends the last line and moves the log to its final name. Throws OutputError.
  void Finish();

  size_t lines() const { return lines_; }
  size_t bytes() const { return bytes_; }  ///< written so far, padding included
  static constexpr size_t kPageBytes = 4096;
  const std::filesystem::path& path() const { return path_; }  ///< the final name
  const std::filesystem::path& partial_path() const { return partial_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  int fd_ = -1;
  bool finished_ = false;
  size_t lines_ = 0;
  size_t bytes_ = 0;
};

/// Rounds v to a multiple of `quantum` (e.g. 1e-4 for 0.1 mm), for compact logs.
double RoundTo(double v, double quantum);

}  // namespace mjr
