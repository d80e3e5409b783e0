// The pressure Poisson solve of the projection behind one interface, so the case file can choose
// the solver: our geometric multigrid (multigrid.h, the default) or HYPRE's Struct PFMG
// (hypre_poisson.h, a cross-check and the route to many machines). Both solve the same discrete
// problem, the 7-point finite-volume Laplacian L of the staggered grid with zero normal gradient
// on bounded faces and periodicity on periodic axes (its formula is in multigrid.h).
#pragma once

#include <limits>
#include <memory>

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

enum class PoissonSolverType { kMultigrid, kHypre };

struct MultigridOptions {
  PoissonSolverType solver = PoissonSolverType::kMultigrid;
  int max_cycles = 40;  // V-cycles, or preconditioned CG iterations (one V-cycle each)
  int pre_sweeps = 2, post_sweeps = 2;
  int max_coarsest_sweeps = 2000;  // Gauss–Seidel on a coarsest level too large to solve directly
  // Accelerate the V-cycles by flexible conjugate gradients (Notay 2000, SIAM J Sci Comput
  // 22:1444): robust where point smoothing loses speed on stretched, anisotropic cells.
  bool krylov = true;
  // Zebra line relaxation where cells are strongly anisotropic (a coupling ratio above 100,
  // multigrid.h); false: points only.
  bool line_smoothing = true;
  // A coarsest level of at most this many cells is solved exactly (dense LU, factored once).
  int max_direct_cells = 1024;
  void Check() const;
};
using PoissonOptions = MultigridOptions;

struct PoissonSummary {
  int cycles = -1;  // -1: Solve was not called
  double initial_residual = std::numeric_limits<double>::quiet_NaN();  // max |rhs − Lφ|, 1/s (for φ in m²/s)
  double residual = std::numeric_limits<double>::quiet_NaN();
  bool converged = false;
};

class PoissonSolver {
 public:
  virtual ~PoissonSolver() = default;
  // Solves Lφ = rhs to max |rhs − Lφ| ≤ TOLERANCE. RHS is cell-sized; its (volume-weighted) mean
  // is removed in place. PHI holds the first guess (a warm start) and receives the solution, of
  // zero mean, with its periodic ghosts filled.
  virtual PoissonSummary Solve(Array3& rhs, Array3* phi, double tolerance) = 0;
  // Solve from the first guess φ = 0, whatever PHI holds (the projection's pressure increment):
  // a solver may then skip the passes that zero PHI and apply L to it.
  virtual PoissonSummary SolveFromZero(Array3& rhs, Array3* phi, double tolerance) {
    phi->Fill(0);
    return Solve(rhs, phi, tolerance);
  }
  virtual const char* name() const = 0;
};

// The solver OPTIONS.solver names, for GRID. Throws InputError when it is not available.
std::unique_ptr<PoissonSolver> MakePoissonSolver(const Grid& grid, const PoissonOptions& options);

}  // namespace hoverlab::cfd
