// Initial velocity fields: rest, uniform flow, and the 2D Taylor–Green vortex in the x–y plane,
//   u = −U cos(kx′) sin(ky′) F(t),  v = U sin(kx′) cos(ky′) F(t),  F = exp(−2νk²t),
// x′ = x − x_min, y′ = y − y_min, with p/ρ = −(U²/4)(cos 2kx′ + cos 2ky′) F² (exact for any ν).
#pragma once

#include <Eigen/Core>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

struct TaylorGreen {
  double velocity_m_s = 1;
  double wavenumber_1_m = 1;
  double nu_m2_s = 0;
  // Writes the exact velocity (and φ) at time T into STATE, ghosts excluded.
  void Set(const Grid& grid, double t_s, FlowState* state) const;
};

void SetUniformVelocity(const Grid& grid, const Eigen::Vector3d& velocity_m_s, FlowState* state);

// Position of the point (i, j, k) of location C (0..2 the faces of that component, 3 the centres).
Eigen::Vector3d PointPosition(const Grid& grid, int c, int i, int j, int k);

}  // namespace hoverlab::cfd
