#pragma once
// File helpers of the dataset writers beyond common/file_io.h: clearing temporaries
// after a kill, linking shared files.

#include <filesystem>
#include <string>

namespace mjr::training::internal {


/// Makes `link` name the same file as `target` (hard link; a copy where links fail).
void LinkOrCopy(const std::filesystem::path& target, const std::filesystem::path& link);

}  // namespace mjr::training::internal
