#pragma once
// Writing outputs all or nothing: single files and sets of files written to temporary
// names, flushed to the device (fsync) and renamed into place, so that a failure, a kill or
// a power loss never leaves a partial file under a final name.

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mjr {

/// An output could not be written; what() names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The temporary name a file is staged under before its rename: ".<name>.tmp.<pid>" in
/// the same folder.
std::filesystem::path TemporaryNameFor(const std::filesystem::path& file);

/// Writes files into `dir` all or nothing: each is written to its temporary name first and
/// renamed once every one succeeded; on failure the temporaries (and `dir`, if this set
/// created it) are removed and OutputError is thrown. Non-copyable.
class AtomicFileSet {
 public:
  /// Creates `dir` (and its parents) when missing. Throws OutputError.
  explicit AtomicFileSet(std::filesystem::path dir);
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;

  /// Stages an encoded image (format from the extension of `name`, OpenCV's defaults).
  void AddImage(const std::string& name, const cv::Mat& image);
  /// Stages bytes under `name`, a path relative to the folder whose parent folders exist.
  void AddText(const std::string& name, std::string_view bytes);
  /// Moves every staged file into place. Throws OutputError.
  void Commit();

 private:
  void Abort() noexcept;
  std::filesystem::path dir_;
  bool created_dir_ = false;
  bool committed_ = false;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // tmp, final
};

/// Writes `bytes` to `file` atomically (staged, then renamed), making parent folders.
/// Throws OutputError naming the file.
void WriteFileAtomic(const std::filesystem::path& file, std::string_view bytes);

/// Removes the temporaries (TemporaryNameFor) that processes no longer running left in
/// `dir` (and its subfolders when `recursive`): what a kill -9 left between a write and its
/// rename. A temporary of a live process on this machine is kept; one whose pid now
/// belongs to a process that started after the temporary was last written (pids are
/// reused) is not. Errors are ignored.
/// Returns the number removed.
int RemoveStaleTemporaries(const std::filesystem::path& dir, bool recursive);

/// Why `file` could not be opened for reading, just after the open failed: "no such
/// file", "is a folder, not a file", or the system's reason ("Permission denied").
std::string UnreadableReason(const std::filesystem::path& file);

/// Reads a whole file; on failure returns nullopt and sets *why ("no such file", "is a
/// folder, not a file", "Permission denied", ...).
std::optional<std::string> TryReadFile(const std::filesystem::path& file, std::string* why);

/// Reads a whole file. Throws std::runtime_error naming it and the reason (missing, a
/// folder, unreadable).
std::string ReadFileBytes(const std::filesystem::path& file);

}  // namespace mjr
