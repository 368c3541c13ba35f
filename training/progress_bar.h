#pragma once
// A one-line progress bar on stderr: "[#####-----] 40/100 images  3.2 img/s  ETA 0:18".
// Uses the wall clock for display only; nothing it measures is written to any output.

#include <chrono>
#include <cstdio>
#include <string>

namespace mjr::training {

class ProgressBar {
 public:
  /// `total` items of which `done` are already done (resumed), printed to `out` (nullptr =
  /// silent).
  ProgressBar(int total, int done, std::FILE* out);
  /// One more item done; redraws at most every 0.2 s and on the last item.
  void Step();
  /// Ends the line.
  void Finish();
  /// The line as it would be drawn now.
  std::string Line() const;

 private:
  int total_, done_, start_done_;
  std::FILE* out_;
  bool drawn_current_ = false;  // the last Step() drew the current count
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace mjr::training
