#include "run/plot_panel.h"

#include <algorithm>
#include <cmath>

#include "training/eval/mem_plot.h"

namespace mjr::run {

using training::PlotMarker;
using training::kPlotBackground;
using training::kPlotFirstSeries;
using training::kPlotGrid;
using training::kPlotInk;
using training::kPlotSeriesColours;

void DrawPanel(const Panel& p, const std::vector<Series>& series) {
  plschr(0, kPlotCharScale);
  plvpor(p.vx0, p.vx1, p.vy0, p.vy1);
  plwind(p.log_x ? std::log10(p.x_min) : p.x_min, p.log_x ? std::log10(p.x_max) : p.x_max,
         p.y_min, p.y_max);
  const bool categories = !p.x_categories.empty();
  plcol0(kPlotGrid);
  plbox(categories ? "" : p.log_x ? "gl" : "g", 0, 0, p.log_y ? "gl" : "g", 0, 0);
  plcol0(kPlotInk);
  plbox(categories ? "bc" : p.log_x ? "bcnstl" : "bcnst", 0, 0, p.log_y ? "bcnstlv" : "bcnstv", 0,
        0);
  // A category axis: each name under its position.
  for (size_t i = 0; i < p.x_categories.size(); ++i) {
    const double at = (static_cast<double>(i) - p.x_min) / (p.x_max - p.x_min);
    plmtex("b", 1.5, at, 0.5, p.x_categories[i].c_str());
  }
  pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    plcol0(kPlotFirstSeries + static_cast<int>(i % kPlotSeriesColours));
    // Runs of consecutive defined points: a line each, and the markers.
    std::vector<PLFLT> xs, ys;
    auto flush = [&] {
      if (s.line && xs.size() >= 2) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      if (!xs.empty())
        plstring(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), PlotMarker(i));
      xs.clear();
      ys.clear();
    };
    for (size_t k = 0; k < s.x.size(); ++k) {
      if (!s.y[k]) {
        flush();
        continue;
      }
      xs.push_back(p.log_x ? std::log10(s.x[k]) : s.x[k]);
      ys.push_back(p.log_y ? std::log10(std::max(*s.y[k], 1e-3)) : *s.y[k]);
    }
    flush();
  }
  // Legend.
  const int n = static_cast<int>(series.size());
  std::vector<PLINT> opt(n), text_colours(n, kPlotInk), colours(n),
      styles(n, 1), symbol_numbers(n, 3);
  std::vector<PLFLT> widths(n, 1.0), symbol_scales(n, 1.0);
  std::vector<const char*> text(n), symbols(n);
  for (int i = 0; i < n; ++i) {
    opt[i] = series[i].line ? PL_LEGEND_LINE | PL_LEGEND_SYMBOL : PL_LEGEND_SYMBOL;
    colours[i] = kPlotFirstSeries + i % kPlotSeriesColours;
    text[i] = series[i].name.c_str();
    symbols[i] = PlotMarker(i);
  }
  PLFLT legend_width = 0, legend_height = 0;
  plschr(0, 0.65);
  pllegend(&legend_width, &legend_height, PL_LEGEND_BOUNDING_BOX,
           p.legend_position | PL_POSITION_INSIDE, 0.02, 0.02, 0.08,
           kPlotBackground, kPlotInk, 1, 0, 0, n, opt.data(), 1.0, 1.0, 2.0, 0.0, text_colours.data(),
           text.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(),
           widths.data(), colours.data(), symbol_scales.data(), symbol_numbers.data(),
           symbols.data());
  plschr(0, kPlotCharScale);
}

}  // namespace mjr::run
