#pragma once
// The one progress bar: "[#####-------] 40/100 images  3.2 img/s  ETA 0:00:18" on a
// terminal, redrawn in place at most every 0.2 s; elsewhere (a CI log) a full line at most
// every 5 s. Uses the wall clock for display only: nothing it measures is written to any
// output file.

#include <chrono>
#include <cstdio>
#include <string>

namespace mjr {

/// How a bar names its amounts.
struct ProgressStyle {
  std::string unit = "images";      ///< after "done/total"
  std::string rate_unit = "img/s";  ///< after the rate
  int decimals = 0;                 ///< of done and total
  int width = 24;                   ///< characters of the bar itself
};

/// Progress of `total` units of work. Non-copyable.
class ProgressBar {
 public:
  /// `done` units are already done (a resumed job) and do not count towards the rate.
  /// `out` nullptr = silent.
  ProgressBar(double total, double done, std::FILE* out, ProgressStyle style = {});
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// One more unit done.
  void Step() { Update(done_ + 1); }
  /// `done` units done; draws when it is time to, and always on reaching the total.
  void Update(double done);
  /// Ends the line (drawing the final state first if it was not drawn).
  void Finish();
  /// The line as it would be drawn now.
  std::string Line() const;

 private:
  double total_, done_, start_done_;
  std::FILE* out_;
  ProgressStyle style_;
  bool tty_ = false;
  bool drawn_current_ = false;  // the last Update() drew the current count
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace mjr
