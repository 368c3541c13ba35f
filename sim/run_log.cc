#include "sim/run_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "common/check.h"
#include "common/file_io.h"

namespace mjr {

RunLog::RunLog(const std::filesystem::path& file)
    : path_(file), partial_(file.string() + ".partial") {
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw OutputError(partial_.string() + ": cannot create run log: " + std::strerror(errno));
  }
}

RunLog::~RunLog() {
  if (fd_ >= 0) ::close(fd_);
  if (finished_) return;
  std::error_code ec;
  std::filesystem::remove(partial_, ec);  // an error ended the run: nothing half-written stays
}

void RunLog::Finish() {
  MJR_CHECK(fd_ >= 0);
  // The last line's newline (one byte: it cannot be torn).
  // Then the whole log to the device before its rename (see WriteFileAtomic).
  const bool ended = (lines_ == 0 || ::write(fd_, "\n", 1) == 1) && ::fsync(fd_) == 0;
  const int write_errno = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!ended) {
    throw OutputError(partial_.string() + ": cannot write run log: " + std::strerror(write_errno));
  }
  if (!closed) {
    throw OutputError(partial_.string() + ": cannot close run log: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw OutputError(path_.string() + ": cannot move the run log into place: " + ec.message());
  finished_ = true;
}

void RunLog::Write(const nlohmann::ordered_json& record) {
  WriteLine(record.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

void RunLog::WriteLine(std::string line) {
  MJR_CHECK(line.find('\n') == std::string::npos);
  // One write() per line, inside one page (see the header): [padding] [newline] line.
  std::string out;
  const size_t need = line.size() + (lines_ > 0 ? 1 : 0);
  const size_t room = kPageBytes - bytes_ % kPageBytes;
  if (need > room && need <= kPageBytes) out.append(room, ' ');
  if (lines_ > 0) out.push_back('\n');
  out += line;
  const ssize_t n = ::write(fd_, out.data(), out.size());
  if (n != static_cast<ssize_t>(out.size())) {
    // A short write: the rest, written now, fails with the reason (a full disk, the file
    // size limit) or, rarely, goes through.
    const bool rest = n >= 0 && ::write(fd_, out.data() + n, out.size() - static_cast<size_t>(n)) ==
                                    static_cast<ssize_t>(out.size() - static_cast<size_t>(n));
    if (!rest) {
      throw OutputError(partial_.string() + ": cannot write run log: " + std::strerror(errno));
    }
  }
  ++lines_;
  bytes_ += out.size();
}

double RoundTo(double v, double quantum) {
  // Divide by the (integer) inverse so that e.g. 0.3 prints as 0.3, not 0.30000000000000004.
  const double inverse = std::round(1.0 / quantum);
  const double r =
      inverse >= 1 ? std::round(v * inverse) / inverse : std::round(v / quantum) * quantum;
  return r == 0 ? 0.0 : r;  // no "-0"
}

}  // namespace mjr
