#include "training/eval/mem_plot.h"

#include <plplot/plplot.h>

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace mjr::training {
namespace {

constexpr unsigned char kPalette[kPlotFirstSeries + kPlotSeriesColours][3] = {
    {255, 255, 255}, {0, 0, 0},       {220, 220, 220}, {31, 119, 180},
    {214, 39, 40},   {44, 160, 44},   {255, 127, 14},  {148, 103, 189},
    {140, 86, 75},   {227, 119, 194}, {23, 190, 207}};
constexpr const char* kMarkers[] = {"#(840)", "#(841)", "#(842)", "#(843)",
                                    "#(844)", "#(850)", "#(851)", "#(852)"};

std::mutex& PlotMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

const char* PlotMarker(size_t i) { return kMarkers[i % (sizeof kMarkers / sizeof kMarkers[0])]; }

MemPlot::MemPlot(int width, int height)
    : lock_(PlotMutex()), rgb_(height, width, CV_8UC3, cv::Scalar(255, 255, 255)) {
  PLINT previous = 0, stream = -1;
  plgstrm(&previous);
  plmkstrm(&stream);
  previous_ = previous;
  stream_ = stream;
  if (stream_ < 0) throw std::runtime_error("PLplot: no free plot stream");
  plsdev("mem");
  plsmem(width, height, rgb_.data);  // the driver only draws; the buffer starts white
  plscmap0n(kPlotFirstSeries + kPlotSeriesColours);
  for (int i = 0; i < kPlotFirstSeries + kPlotSeriesColours; ++i) {
    plscol0(i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  }
  plinit();
}

MemPlot::~MemPlot() {
  plsstrm(stream_);
  plend1();
  plsstrm(previous_);
}

cv::Mat MemPlot::Bgr() const {
  cv::Mat bgr;
  cv::cvtColor(rgb_, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace mjr::training
