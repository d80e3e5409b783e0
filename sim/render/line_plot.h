// Line plots as figures: a plain description (pure data, testable without drawing) and a MathGL
// backend that writes it as PNG or SVG. Used for the study's time-series figures (Fig. 4e of
// kinematics, Figs. 10–11 and 15 of the simulations).
#pragma once

#include <string>
#include <vector>

namespace hoverlab {

struct PlotSeries {
  std::string label;  // in the legend; MathGL's TeX-like markup (\theta_b) allowed
  std::vector<double> x, y;  // NaN breaks the line
  std::string style = "b-";  // MathGL pen: colour, dash, marker (e.g. "r-2", "k o" for markers only)
};

struct PlotArrow {
  double x0, y0, x1, y1;
  std::string style = "r-A";  // MathGL pen; 'A' puts the arrow head at the end
};

struct LinePlot {
  std::string title, x_label, y_label;  // MathGL markup: write "\\_" for a literal underscore
  std::vector<PlotSeries> series;
  // Vertical marks across the plot (for example half-stroke boundaries), at these x.
  std::vector<double> vertical_marks;
  std::vector<PlotArrow> arrows;
  bool equal_axes = false;  // one unit is as long along x as along y (for drawings in space)
  int width_px = 1200, height_px = 700;
};

// The range [min, max] of the finite values of every series along X (AXIS = 0) or Y (1), padded by
// a twentieth on each side; {0, 1} when nothing is finite.
std::pair<double, double> PlotRange(const LinePlot& plot, int axis);

// Writes PNG (PATH ends in .png) or SVG (.svg); throws InputError for another extension.
void WriteLinePlot(const LinePlot& plot, const std::string& path);

}  // namespace hoverlab
