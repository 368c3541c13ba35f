#include "training/dataset/file_util.h"

#include <vector>

#include "common/file_io.h"

namespace mjr::training::internal {

void LinkOrCopy(const std::filesystem::path& target, const std::filesystem::path& link) {
  std::error_code ec;
  std::filesystem::create_directories(link.parent_path(), ec);
  std::filesystem::remove(link, ec);
  std::filesystem::create_hard_link(target, link, ec);
  if (ec) WriteFileAtomic(link, ReadFileBytes(target));
}

}  // namespace mjr::training::internal
