#include "common/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace mjr {

ProgressBar::ProgressBar(double total, double done, std::FILE* out, ProgressStyle style)
    : total_(total),
      done_(done),
      start_done_(done),
      out_(out),
      style_(std::move(style)),
      tty_(out && ::isatty(::fileno(out))),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::hours(1)) {}

std::string ProgressBar::Line() const {
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double made = done_ - start_done_;
  const double rate = secs > 0 ? made / secs : 0;
  const int w = style_.width;
  const int fill = total_ > 0 ? std::clamp(static_cast<int>(w * done_ / total_), 0, w) : w;
  std::string bar(fill, '#');
  bar += std::string(w - fill, '-');
  char buf[256];
  const int d = style_.decimals;
  int n = std::snprintf(buf, sizeof buf, "[%s] %.*f/%.*f %s  %.*f %s", bar.c_str(), d, done_, d,
                        total_, style_.unit.c_str(),
                        rate >= 100  ? 0
                        : rate >= 10 ? 1
                                     : 2,
                        rate, style_.rate_unit.c_str());
  if (rate > 0 && done_ < total_ && n > 0 && n < static_cast<int>(sizeof buf)) {
    const long eta = std::lround((total_ - done_) / rate);
    if (eta < 360000) {
      std::snprintf(buf + n, sizeof buf - n, "  ETA %ld:%02ld:%02ld", eta / 3600, eta / 60 % 60,
                    eta % 60);
    }
  }
  return buf;
}

void ProgressBar::Update(double done) {
  done_ = done;
  drawn_current_ = false;
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto every = tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (done_ < total_ && now - last_draw_ < every) return;
  last_draw_ = now;
  drawn_current_ = true;
  std::fprintf(out_, tty_ ? "\r%s" : "%s\n", Line().c_str());
  std::fflush(out_);
}

void ProgressBar::Finish() {
  if (!out_) return;
  if (!drawn_current_) {
    std::fprintf(out_, tty_ ? "\r%s\n" : "%s\n", Line().c_str());
  } else if (tty_) {
    std::fputc('\n', out_);
  }
  std::fflush(out_);
}

}  // namespace mjr
