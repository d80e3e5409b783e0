// Figures of a flight, shared by the reduced model (hoverlab simulate) and the CFD's free moth
// (hoverlab cfd), so the two runs of one case look alike.
#pragma once

#include <string>
#include <vector>

#include "sim/flight/flight_run.h"
#include "sim/render/line_plot.h"

namespace hoverlab::app {

// The study's Figs. 10–11: pitch of the body, of the stroke plane and between them, in degrees
// against t/T.
LinePlot PitchFigure(const std::vector<FlightSample>& samples, double period_s, const std::string& title);

// TEXT with MathGL's markup characters escaped ('_' is a subscript there), for titles from names.
std::string MathGlEscaped(const std::string& text);

}  // namespace hoverlab::app
