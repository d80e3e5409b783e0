// Scalar measures of a staggered velocity field: discrete divergence (the one the projection
// zeroes), the convective CFL number, kinetic energy.
#pragma once

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

// (∇·u)_c = Σ_d (u_d(face c+1) − u_d(face c)) / h_d(c), 1/s, into the cell-sized OUT.
void Divergence(const Grid& grid, const Array3 vel[3], Array3* out);
// max_c |∇·u| over the cells.
double MaxAbsDivergence(const Grid& grid, const Array3 vel[3]);
// dt · max_c Σ_d |ū_d| / h_d with ū_d the mean of the two face values; +inf if a value is not
// finite (so a diverged run is caught by the same pass).
double CflNumber(const Grid& grid, const Array3 vel[3], double dt_s);
// Where CflNumber's maximum is: the cell (i, j, k) of the largest dt Σ_d |ū_d| / h_d, the first
// non-finite one if any (cfl then +inf), in index order among equals. One serial pass: for the
// message of a run whose CFL number passes 1, not for every step.
struct CflCell {
  double cfl = 0;
  int i = 0, j = 0, k = 0;
};
CflCell LargestCflCell(const Grid& grid, const Array3 vel[3], double dt_s);
// ½ ∫ |u|² dV from cell-centred averages, m⁵/s² (times ρ: joules).
double KineticEnergyPerDensity(const Grid& grid, const Array3 vel[3]);

}  // namespace hoverlab::cfd
