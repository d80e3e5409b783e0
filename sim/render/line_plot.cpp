#include "sim/render/line_plot.h"

#include <mgl2/mgl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"

namespace hoverlab {

std::pair<double, double> PlotRange(const LinePlot& plot, int axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& series : plot.series) {
    for (double v : axis == 0 ? series.x : series.y) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi - lo < 1e-12) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = (hi - lo) / 20;
  return {lo - pad, hi + pad};
}

void WriteLinePlot(const LinePlot& plot, const std::string& path) {
  const bool png = path.ends_with(".png");
  if (!png && !path.ends_with(".svg")) throw InputError::In(path, "expected a figure name ending in .png or .svg");
  mglGraph graph(0, plot.width_px, plot.height_px);
  graph.SetFontSizePT(9);
  graph.SubPlot(1, 1, 0, "<_");
  if (!plot.title.empty()) graph.Title(plot.title.c_str(), "", -1.4);
  auto [x0, x1] = PlotRange(plot, 0);
  auto [y0, y1] = PlotRange(plot, 1);
  for (const auto& a : plot.arrows) {
    x0 = std::min({x0, a.x0, a.x1});
    x1 = std::max({x1, a.x0, a.x1});
    y0 = std::min({y0, a.y0, a.y1});
    y1 = std::max({y1, a.y0, a.y1});
  }
  y1 += 0.1 * static_cast<double>(plot.series.size()) * (y1 - y0);  // room for the legend above the data
  if (plot.equal_axes) {
    // Widen the shorter range so that data units are square on the canvas (the plot area is
    // about as wide as the canvas and 0.8 of its height once labels are placed).
    const double aspect = 0.8 * plot.width_px / plot.height_px;
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    const double half_w = std::max(0.5 * (x1 - x0), 0.5 * (y1 - y0) * aspect);
    x0 = cx - half_w;
    x1 = cx + half_w;
    y0 = cy - half_w / aspect;
    y1 = cy + half_w / aspect;
  }
  graph.SetRanges(x0, x1, y0, y1);
  graph.SetOrigin(x0, y0);
  graph.Grid("xy", "h=");
  graph.Axis();
  graph.Label('x', plot.x_label.c_str(), 0);
  graph.Label('y', plot.y_label.c_str(), 0);
  for (double x : plot.vertical_marks) {
    graph.Line(mglPoint(x, y0), mglPoint(x, y1), "k:");
  }
  for (const auto& a : plot.arrows) graph.Line(mglPoint(a.x0, a.y0), mglPoint(a.x1, a.y1), a.style.c_str());
  for (const auto& series : plot.series) {
    if (series.x.empty()) continue;
    mglData x(static_cast<int>(series.x.size()), series.x.data());
    mglData y(static_cast<int>(series.y.size()), series.y.data());
    graph.Plot(x, y, series.style.c_str());
    if (!series.label.empty()) graph.AddLegend(series.label.c_str(), series.style.c_str());
  }
  graph.Legend(3, "#");
  if (png) {
    graph.WritePNG(path.c_str(), "", false);
  } else {
    graph.WriteSVG(path.c_str());
  }
}

}  // namespace hoverlab
