// Fields as a legacy-format VTK rectilinear grid (binary, big-endian float32, as the format
// requires), which ParaView and VisIt open: the grid's face coordinates as the points, and per
// cell the velocity (the mean of each component's two faces), the pressure p = ρφ, and the solid
// flag of immersed bodies when there are any.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

// SOLID may be empty (no bodies) or hold one flag per cell, indexed like FlowState::phi.
std::string VtkRectilinearGrid(const Grid& grid, const FlowState& state, double density_kg_m3,
                               const std::vector<std::uint8_t>& solid, const std::string& title);

}  // namespace hoverlab::cfd
