#include "training/progress_bar.h"

#include <algorithm>

namespace mjr::training {

ProgressBar::ProgressBar(int total, int done, std::FILE* out)
    : total_(total), done_(done), start_done_(done), out_(out),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

std::string ProgressBar::Line() const {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int made = done_ - start_done_;
  const double rate = secs > 0 ? made / secs : 0;
  const int width = 24;
  const int fill = total_ > 0 ? width * done_ / total_ : width;
  std::string bar(fill, '#');
  bar += std::string(width - fill, '-');
  char buf[160];
  if (rate > 0 && done_ < total_) {
    const int eta = static_cast<int>((total_ - done_) / rate + 0.5);
    std::snprintf(buf, sizeof buf, "[%s] %d/%d images  %.1f img/s  ETA %d:%02d:%02d", bar.c_str(),
                  done_, total_, rate, eta / 3600, eta / 60 % 60, eta % 60);
  } else {
    std::snprintf(buf, sizeof buf, "[%s] %d/%d images  %.1f img/s", bar.c_str(), done_, total_, rate);
  }
  return buf;
}

void ProgressBar::Step() {
  ++done_;
  drawn_current_ = false;
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  drawn_current_ = true;
  std::fprintf(out_, "\r%s", Line().c_str());
  std::fflush(out_);
}

void ProgressBar::Finish() {
  if (!out_) return;
  if (drawn_current_) {
    std::fputc('\n', out_);
  } else {
    std::fprintf(out_, "\r%s\n", Line().c_str());
  }
  std::fflush(out_);
}

}  // namespace mjr::training
