#pragma once
// Small file helpers of the dataset writers: write-then-rename, whole-file reads.

#include <filesystem>
#include <string>

namespace mjr::training::internal {

/// Writes `bytes` to `file` atomically (temporary ".<name>.tmp.<pid>" then rename), making
/// parent folders. Throws OutputError naming the file.
void WriteFileAtomic(const std::filesystem::path& file, const std::string& bytes);

/// Reads a whole file. Throws std::runtime_error naming it.
std::string ReadFileBytes(const std::filesystem::path& file);

/// Removes leftover temporaries (".*.tmp.*") under `dir`, recursively.
void RemoveTemporaries(const std::filesystem::path& dir);

/// Makes `link` name the same file as `target` (hard link; a copy where links fail).
void LinkOrCopy(const std::filesystem::path& target, const std::filesystem::path& link);

}  // namespace mjr::training::internal
