// The time loop of `hoverlab cfd` for a case with a "moth" section (sim/cfd/moth_flow.h).
#pragma once

#include <string>

#include "sim/cfd/case_file.h"

namespace hoverlab::app {

// Runs C (which has a moth) for STEPS steps into OUT_DIR: forces.csv (loads of body and wings,
// placement, control torque, solver diagnostics per step), summary.json (cycle means of the
// vertical force against the weight, time per wingbeat), case.json and VTK fields. Returns the
// exit status (3 when the flow diverged).
int RunMothCfd(const cfd::CfdCase& c, long steps, const std::string& out_dir);

}  // namespace hoverlab::app
