// The mutable state of a flow simulation (the constant grid and case live elsewhere): staggered
// velocity, kinematic pressure φ = p/ρ at cell centres, and the explicit terms of the previous
// step that Adams–Bashforth needs. Everything a bitwise-identical restart needs is here.
#pragma once

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

struct FlowState {
  Array3 vel[3];      // u, v, w on the x-, y-, z-faces, m/s
  Array3 phi;         // kinematic pressure p/ρ at cell centres, m²/s²
  Array3 explicit_prev[3];  // H = −∇·(uu) + ν∇²u of the previous step, m/s²
  long step = 0;      // steps taken; the time is step · dt
  bool has_history = false;  // false before the first step: that step is forward Euler
};

// Zero fields sized for GRID.
FlowState MakeFlowState(const Grid& grid);

}  // namespace hoverlab::cfd
