#include "common/file_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/png.h"

namespace mjr {
namespace {

// Writes bytes to `file`; returns "" or the reason it failed (the file is then removed).
std::string WriteBytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  if (f) f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (f) f.flush();
  if (f) return "";
  const std::string why = std::strerror(errno);
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return why;
}

}  // namespace

std::filesystem::path TemporaryNameFor(const std::filesystem::path& file) {
  return file.parent_path() /
         ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

AtomicFileSet::AtomicFileSet(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec)) {
    if (!std::filesystem::is_directory(dir_, ec)) {
      throw OutputError(dir_.string() + ": exists and is not a directory");
    }
  } else {
    if (!std::filesystem::create_directories(dir_, ec) || ec) {
      throw OutputError(dir_.string() + ": cannot create output folder (" +
                        (ec ? ec.message() : std::string("unknown error")) + ")");
    }
    created_dir_ = true;
  }
}

AtomicFileSet::~AtomicFileSet() {
  if (!committed_) Abort();
}

void AtomicFileSet::Abort() noexcept {
  std::error_code ec;
  for (const auto& [tmp, final_path] : staged_) std::filesystem::remove(tmp, ec);
  staged_.clear();
  if (created_dir_) std::filesystem::remove(dir_, ec);  // only succeeds if empty
  created_dir_ = false;
}

void AtomicFileSet::AddText(const std::string& name, std::string_view bytes) {
  const std::filesystem::path final_path = dir_ / name;
  const std::filesystem::path tmp = TemporaryNameFor(final_path);
  const std::string why = WriteBytes(tmp, bytes);
  if (!why.empty()) {
    Abort();
    throw OutputError(final_path.string() + ": cannot write (" + why + ")");
  }
  staged_.emplace_back(tmp, final_path);
}

void AtomicFileSet::AddImage(const std::string& name, const cv::Mat& image) {
  std::string bytes;
  try {
    bytes = EncodeImage(std::filesystem::path(name).extension().string(), image);
  } catch (const std::runtime_error&) {
    Abort();
    throw OutputError((dir_ / name).string() + ": cannot encode image");
  }
  AddText(name, bytes);
}

void AtomicFileSet::Commit() {
  for (const auto& [tmp, final_path] : staged_) {
    std::error_code ec;
    std::filesystem::rename(tmp, final_path, ec);
    if (ec) {
      Abort();
      throw OutputError(final_path.string() + ": cannot move into place (" + ec.message() + ")");
    }
  }
  staged_.clear();
  committed_ = true;
}

void WriteFileAtomic(const std::filesystem::path& file, std::string_view bytes) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  const std::filesystem::path tmp = TemporaryNameFor(file);
  const std::string why = WriteBytes(tmp, bytes);
  if (!why.empty()) throw OutputError(file.string() + ": cannot write (" + why + ")");
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw OutputError(file.string() + ": cannot move into place (" + ec.message() + ")");
  }
}

std::string ReadFileBytes(const std::filesystem::path& file) {
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error(file.string() + ": cannot read");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace mjr
