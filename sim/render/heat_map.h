// Heat maps as figures (the study's stability maps, Figs. 9 and 13): values on a rectangular grid
// drawn as colours with a colour bar, contour lines at chosen levels (the 20° bifurcation) and
// optional marked points (Case 1, Case 2). A plain description, testable without drawing, and a
// MathGL backend (Dens + Colorbar + Cont) that writes PNG or SVG.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hoverlab {

struct HeatMap {
  std::string title, x_label, y_label;           // MathGL markup: write "\\_" for a literal underscore
  std::vector<double> x, y;                      // grid coordinates, increasing: n_x and n_y of them
  std::vector<double> values;                    // value (i, j) at i + n_x j
  double value_min = 0, value_max = 1;           // the colour range; values outside it are drawn at its ends
  std::vector<double> contour_levels;            // black lines
  std::vector<std::pair<double, double>> marks;  // (x, y) drawn as white circles
  std::string scheme = "BbcyrR";                 // MathGL colour scheme, low to high
  int width_px = 1000, height_px = 800;
};

// The values as drawn: clipped into [value_min, value_max]; NaN (no value) becomes value_max.
std::vector<double> DrawnValues(const HeatMap& map);

// Writes PNG (PATH ends in .png) or SVG (.svg). Throws InputError for another extension or a grid
// whose sizes disagree.
void WriteHeatMap(const HeatMap& map, const std::string& path);

}  // namespace hoverlab
