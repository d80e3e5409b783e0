// Geometric multigrid for the pressure Poisson equation of the projection, matrix-free on the
// stretched grid. The operator is the 7-point finite-volume Laplacian
//   (Lφ)_i = Σ_d [ (φ_{i+e_d} − φ_i)/g_{i+½} − (φ_i − φ_{i−e_d})/g_{i−½} ] / h_i ,
// with h the cell widths and g the centre gaps of each axis (1D arrays, so no matrix is stored),
// zero normal gradient on bounded faces (the projection prescribes the boundary normal velocity)
// and periodicity on periodic axes. It is exactly D·G, the divergence of the gradient used by the
// projection, so the divergence left after projecting is dt times the residual here.
//
// Cycle: V(pre, post) with red-black Gauss–Seidel (OpenMP over planes), restriction by volume-
// weighted averaging of the residual, prolongation by linear interpolation between coarse centres
// in each direction (cell-centred multigrid: m_R + m_P = 3 > 2, Wesseling 1992 §5.3), coarse
// operators rediscretised on the coarse faces (every other fine face). An axis is coarsened while
// its cell count is even and at least 4; coarsening stops when some axis of more than one cell
// cannot be halved (grids of m·2^k cells, m ≤ 5, coarsen deepest). The problem is singular (only
// Neumann or periodic conditions): the volume-weighted mean of rhs is removed, and of φ after.
// Reductions are summed plane by plane in a fixed order, so results do not depend on the thread
// count (bitwise-identical restarts).
#pragma once

#include <limits>
#include <vector>

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

struct MultigridOptions {
  int max_cycles = 40;
  int pre_sweeps = 2, post_sweeps = 2;
  int max_coarsest_sweeps = 2000;
  void Check() const;
};

struct PoissonSummary {
  int cycles = -1;  // -1: Solve was not called
  double initial_residual = std::numeric_limits<double>::quiet_NaN();  // max |rhs − Lφ|, 1/s (for φ in m²/s)
  double residual = std::numeric_limits<double>::quiet_NaN();
  bool converged = false;
};

class PoissonMultigrid {
 public:
  explicit PoissonMultigrid(const Grid& grid, MultigridOptions options = {});

  // Solves Lφ = rhs to max |rhs − Lφ| ≤ TOLERANCE. RHS is cell-sized; its mean is removed in place.
  // PHI holds the first guess (a warm start) and receives the solution.
  PoissonSummary Solve(Array3& rhs, Array3* phi, double tolerance);

  int levels() const { return static_cast<int>(levels_.size()); }
  int level_cells(int level, int d) const { return levels_[level].n[d]; }
  // rhs − Lφ on the finest level, for tests.
  void Residual(const Array3& rhs, Array3& phi, Array3* residual) const;

 private:
  struct Level {
    int n[3] = {0, 0, 0};
    bool periodic[3] = {false, false, false};
    bool coarsened[3] = {false, false, false};  // relative to the finer level
    std::vector<double> width[3], cm[3], cp[3];  // coefficients to the lower and upper neighbour
    // Prolongation from the next coarser level into this one: fine cell i takes
    // w0·e(c0) + (1 − w0)·e(c1) along each axis.
    std::vector<int> c0[3], c1[3];
    std::vector<double> w0[3];
    Array3 phi, rhs, res;
  };
  void FillPeriodicGhosts(const Level& level, Array3& a, bool single_cell_axes = false) const;
  void Smooth(const Level& level, Array3& phi, const Array3& rhs, int sweeps) const;
  void ComputeResidual(const Level& level, Array3& phi, const Array3& rhs, Array3& res) const;
  double MaxAbs(const Level& level, const Array3& a) const;
  void RemoveMean(const Level& level, Array3& a) const;
  void VCycle(int l);
  void SolveCoarsest();

  MultigridOptions options_;
  std::vector<Level> levels_;
};

}  // namespace hoverlab::cfd
