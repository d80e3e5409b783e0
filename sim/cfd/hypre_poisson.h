// The pressure Poisson equation solved by HYPRE's Struct interface (Falgout & Yang 2002): conjugate
// gradients preconditioned by one PFMG V(1,1) cycle with red-black Gauss–Seidel (Ashby & Falgout
// 1996), on the same 7-point operator as multigrid.h, assembled once in its symmetric form
// −V·L (V the cell volumes) with periodic axes declared to the grid. A cross-check of our
// multigrid, and the solver that spreads over many machines; on one it is slower (REFERENCES.md).
// HYPRE's stopping test is on the 2-norm, ours on max |rhs − Lφ|: the solve tightens HYPRE's
// tolerance until ours holds (each pass warm-started), and reports all iterations.
// MPI is started on first use when nobody has (one process, no launcher needed) and finalised at
// exit; under a launch the solve runs on this rank alone (MPI_COMM_SELF).
#pragma once

#include <memory>

#include "sim/cfd/poisson_solver.h"

namespace hoverlab::cfd {

class HyprePoisson : public PoissonSolver {
 public:
  HyprePoisson(const Grid& grid, const PoissonOptions& options);
  ~HyprePoisson() override;
  PoissonSummary Solve(Array3& rhs, Array3* phi, double tolerance) override;
  const char* name() const override { return "hypre"; }
  // Matrix assembly and PFMG setup, s (paid again whenever the matrix changes).
  double setup_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoverlab::cfd
