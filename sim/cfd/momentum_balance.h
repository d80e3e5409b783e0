// A control-volume check of the loads on immersed bodies in a closed box: the fluid outside the
// bodies gains momentum only from the bodies and from the walls, so the force of the fluid on
// the bodies is
//   F_bodies = F_walls→fluid − dP/dt,   P = ρ Σ_fluid u dV,
// with F_walls→fluid the pressure the walls exert (p ≈ ρφ at the cells beside them; the wall
// shear is left out). Cycle-averaged this is an estimate of the loads independent of the
// surface integral (moving_surface_forces.h): it sees the flow far from the body, not the probes
// beside a thin wing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/cfd/boundary.h"
#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

// Σ over the wall faces of the pressure force on the fluid, N (faces that are not walls are
// skipped; the box must be closed for the balance above to hold).
Eigen::Vector3d WallPressureForceOnFluid(const Grid& grid, const Boundaries& bc, const FlowState& state,
                                         double density_kg_m3);
// ρ Σ u dV over the points of each component that SOLID[c] (indexed like its Array3) leaves fluid.
Eigen::Vector3d FluidMomentum(const Grid& grid, const FlowState& state, const std::vector<std::uint8_t>* solid[3],
                              double density_kg_m3);

}  // namespace hoverlab::cfd
