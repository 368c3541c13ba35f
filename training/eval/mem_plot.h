#pragma once
// A PLplot picture drawn in memory, shared by the reports that plot (mjrescue eval's, the
// range sweep's): its own stream with the "mem" driver drawing into an RGB buffer, one
// colour map and one set of series markers. PLplot keeps global state, so one MemPlot at a
// time exists in a process: each holds a process-wide lock for its life.

#include <mutex>

#include <opencv2/core.hpp>

namespace mjr::training {

/// Colours of cmap0 that a MemPlot sets: 0 background (white), 1 axes and text (black),
/// 2 grid (light grey), then kPlotSeriesColours series colours (cycled by the caller).
constexpr int kPlotBackground = 0, kPlotInk = 1, kPlotGrid = 2, kPlotFirstSeries = 3,
              kPlotSeriesColours = 8;

/// The Hershey marker of series `i`, cycled: circle, square, triangle, diamond, star,
/// filled circle, filled square, filled triangle.
const char* PlotMarker(size_t i);

/// A PLplot stream of its own drawing with the "mem" driver into a white RGB buffer of
/// width x height; ends the stream and makes the caller's stream current again on
/// destruction. Non-copyable. Throws std::runtime_error when PLplot has no free stream.
class MemPlot {
 public:
  MemPlot(int width, int height);
  ~MemPlot();
  MemPlot(const MemPlot&) = delete;
  MemPlot& operator=(const MemPlot&) = delete;

  /// The picture so far, 8-bit BGR.
  cv::Mat Bgr() const;

 private:
  std::lock_guard<std::mutex> lock_;
  cv::Mat rgb_;  // rows top to bottom, as the mem driver writes them
  int previous_ = 0, stream_ = -1;
};

}  // namespace mjr::training
