#include "common/file_io.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "common/png.h"

namespace mjr {
namespace {

// Writes bytes to `file` and flushes them to the device (fsync), so that the rename that
// follows never puts an empty or short file under a final name, even after a power loss;
// returns "" or the reason it failed (the file is then removed).
std::string WriteBytes(const std::filesystem::path& file, std::string_view bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  const char* at = bytes.data();
  size_t left = bytes.size();
  int failed = 0;
  while (left > 0 && failed == 0) {
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed = n < 0 ? errno : ENOSPC;
      break;
    }
    at += n;
    left -= static_cast<size_t>(n);
  }
  if (failed == 0 && ::fsync(fd) != 0) failed = errno;
  if (::close(fd) != 0 && failed == 0) failed = errno;
  if (failed == 0) return "";
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return std::strerror(failed);
}

// Flushes a folder's entries (the renames into it) to the device. A file system that
// cannot sync folders (EINVAL) is left as it is: the files themselves were synced.
void SyncFolder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::filesystem::path TemporaryNameFor(const std::filesystem::path& file) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + std::string&&.
  std::string name = ".";
  name += file.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  return file.parent_path() / name;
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
      // The message first: Abort() clears staged_, which final_path refers into.
      const std::string message =
          final_path.string() + ": cannot move into place (" + ec.message() + ")";
      Abort();
      throw OutputError(message);
    }
  }
  std::set<std::filesystem::path> folders;
  for (const auto& staged : staged_) folders.insert(staged.second.parent_path());
  for (const std::filesystem::path& folder : folders) SyncFolder(folder);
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
  SyncFolder(file.parent_path());
}

namespace {

// The pid of a temporary's name ".<name>.tmp.<pid>", or -1 when `name` is not one.
long TemporaryPid(const std::string& name) {
  const size_t at = name.rfind(".tmp.");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at == 0) return -1;
  const std::string digits = name.substr(at + 5);
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stol(digits);
}

// When process `pid` started, in seconds since the epoch (from /proc: the boot time plus
// the start in clock ticks), or -1 when it cannot be read (the process is gone).
double ProcessStartTime(long pid) {
  static const double boot = [] {
    std::ifstream stat("/proc/stat");
    std::string key;
    double value = -1;
    while (stat >> key) {
      if (key == "btime") {
        stat >> value;
        break;
      }
    }
    return value;
  }();
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (boot < 0 || !std::getline(in, line)) return -1;
  const size_t paren = line.rfind(')');  // the command name may hold spaces and parentheses
  if (paren == std::string::npos) return -1;
  std::istringstream fields(line.substr(paren + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) return boot + std::stod(field) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  }
  return -1;
}

// Whether the process that wrote `file` (named `pid` in it) is still running. Process ids
// are reused (at most 32768 of them by default), so a live process that started after the
// file was last written is another one, and the file's writer is gone.
bool WriterRunning(const std::filesystem::path& file, long pid) {
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  struct stat st {};
  const double started = ProcessStartTime(pid);
  if (started < 0 || ::stat(file.c_str(), &st) != 0) return true;  // not known: keep it
  // Two seconds of slack: the boot time is given in whole seconds.
  return started <= static_cast<double>(st.st_mtim.tv_sec) + 2.0;
}

}  // namespace

int RemoveStaleTemporaries(const std::filesystem::path& dir, bool recursive) {
  namespace fs = std::filesystem;
  int removed = 0;
  auto consider = [&](const fs::directory_entry& e) {
    std::error_code ec;
    if (!e.is_regular_file(ec)) return;
    const long pid = TemporaryPid(e.path().filename().string());
    if (pid <= 0 || pid == ::getpid()) return;
    if (WriterRunning(e.path(), pid)) return;
    if (fs::remove(e.path(), ec)) ++removed;
  };
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  const auto options = fs::directory_options::skip_permission_denied;
  if (recursive) {
    for (fs::recursive_directory_iterator it(dir, options, ec), end; !ec && it != end;
         it.increment(ec)) {
      consider(*it);
    }
  } else {
    for (fs::directory_iterator it(dir, options, ec), end; !ec && it != end; it.increment(ec)) {
      consider(*it);
    }
  }
  return removed;
}

std::string UnreadableReason(const std::filesystem::path& file) {
  const int err = errno;
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "is a folder, not a file";
  return err != 0 ? std::strerror(err) : "unreadable";
}

std::optional<std::string> TryReadFile(const std::filesystem::path& file, std::string* why) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    *why = "is a folder, not a file";
    return std::nullopt;
  }
  std::ifstream f(file, std::ios::binary);
  if (!f) {
    *why = UnreadableReason(file);
    return std::nullopt;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) {
    *why = std::strerror(errno);
    return std::nullopt;
  }
  return ss.str();
}

std::string ReadFileBytes(const std::filesystem::path& file) {
  std::string why;
  std::optional<std::string> bytes = TryReadFile(file, &why);
  if (!bytes) throw std::runtime_error(file.string() + ": cannot read: " + why);
  return std::move(*bytes);
}

}  // namespace mjr
