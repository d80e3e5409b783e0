#include "sim/render/heat_map.h"

#include <mgl2/mgl.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace hoverlab {

std::vector<double> DrawnValues(const HeatMap& map) {
  std::vector<double> drawn(map.values.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const double v = map.values[k];
    drawn[k] = std::isnan(v) ? map.value_max : std::clamp(v, map.value_min, map.value_max);
  }
  return drawn;
}

void WriteHeatMap(const HeatMap& map, const std::string& path) {
  const bool png = path.ends_with(".png");
  if (!png && !path.ends_with(".svg")) throw InputError::In(path, "expected a figure name ending in .png or .svg");
  const int nx = static_cast<int>(map.x.size()), ny = static_cast<int>(map.y.size());
  if (nx < 2 || ny < 2 || map.values.size() != map.x.size() * map.y.size()) {
    throw InputError::In(path, "a heat map needs at least 2 × 2 values on its grid");
  }
  mglGraph graph(0, map.width_px, map.height_px);
  graph.SetFontSizePT(7);
  graph.SubPlot(1, 1, 0, "<_>");
  if (!map.title.empty()) graph.Title(map.title.c_str(), "", -1.4);
  graph.SetRanges(map.x.front(), map.x.back(), map.y.front(), map.y.back());
  graph.SetRange('c', map.value_min, map.value_max);
  graph.SetOrigin(map.x.front(), map.y.front());
  mglData x(nx, map.x.data()), y(ny, map.y.data());
  const std::vector<double> drawn = DrawnValues(map);
  mglData z(nx, ny, drawn.data());
  graph.Dens(x, y, z, map.scheme.c_str());
  if (!map.contour_levels.empty()) {
    mglData levels(static_cast<int>(map.contour_levels.size()), map.contour_levels.data());
    graph.Cont(levels, x, y, z, "k2_");  // "_": at the bottom of the box, with the colours
  }
  for (const auto& [mx, my] : map.marks) graph.Mark(mglPoint(mx, my), "wo");
  graph.Box();
  graph.Axis();
  graph.Colorbar((map.scheme + ">").c_str());
  graph.Label('x', map.x_label.c_str(), 0);
  graph.Label('y', map.y_label.c_str(), 0);
  if (png) {
    graph.WritePNG(path.c_str(), "", false);
  } else {
    graph.WriteSVG(path.c_str());
  }
}

}  // namespace hoverlab
