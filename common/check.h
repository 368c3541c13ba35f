#pragma once
// Always-on invariant checks (never compiled out, unlike assert()).

#include <sstream>
#include <stdexcept>
#include <string>

namespace mjr {

/// Thrown when an internal invariant does not hold: a bug, not bad input.
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* expr, const char* file, int line,
                                     const std::string& detail) {
  std::ostringstream os;
  os << "invariant failed: " << expr << " at " << file << ":" << line;
  if (!detail.empty()) os << " (" << detail << ")";
  throw InvariantError(os.str());
}
}  // namespace internal
}  // namespace mjr

/// MJR_CHECK(cond) / MJR_CHECK_MSG(cond, "detail" << value): throw InvariantError when false.
#define MJR_CHECK(cond)                                                       \
  do {                                                                        \
    if (!(cond)) ::mjr::internal::CheckFailed(#cond, __FILE__, __LINE__, ""); \
  } while (0)
#define MJR_CHECK_MSG(cond, msg)                                                    \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::ostringstream mjr_check_os_;                                             \
      mjr_check_os_ << msg;                                                         \
      ::mjr::internal::CheckFailed(#cond, __FILE__, __LINE__, mjr_check_os_.str()); \
    }                                                                               \
  } while (0)
