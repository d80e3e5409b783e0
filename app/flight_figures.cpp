#include "app/flight_figures.h"

#include "core/constants.h"

namespace hoverlab::app {

LinePlot PitchFigure(const std::vector<FlightSample>& samples, double period_s, const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "t/T";
  plot.y_label = "pitch (deg)";
  PlotSeries body{"body \\theta_b", {}, {}, "b-2"};
  PlotSeries stroke{"stroke plane \\theta_w", {}, {}, "r-2"};
  PlotSeries relative{"stroke plane re body \\theta_w - \\theta_b", {}, {}, "G-2"};
  for (const FlightSample& s : samples) {
    const double beat = s.time_s / period_s;
    body.x.push_back(beat);
    body.y.push_back(s.body_pitch_rad * kDegPerRad);
    stroke.x.push_back(beat);
    stroke.y.push_back(s.stroke_plane_rad * kDegPerRad);
    relative.x.push_back(beat);
    relative.y.push_back((s.stroke_plane_rad - s.body_pitch_rad) * kDegPerRad);
  }
  plot.series = {body, stroke, relative};
  return plot;
}

std::string MathGlEscaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '_') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

}  // namespace hoverlab::app
