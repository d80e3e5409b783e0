// The incompressible Navier–Stokes solver: one fractional step per call (see projection.cpp for
// the equations). Options in, StepStats out; the state is a FlowState the caller may read,
// checkpoint and restore.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "sim/cfd/array3.h"
#include "sim/cfd/boundary.h"
#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"
#include "sim/cfd/multigrid.h"
#include "sim/cfd/poisson_solver.h"

namespace hoverlab::cfd {

class GhostCells;
class ImmersedBoundary;

struct CfdOptions {
  double density_kg_m3 = 1;
  double kinematic_viscosity_m2_s = std::numeric_limits<double>::quiet_NaN();
  double dt_s = std::numeric_limits<double>::quiet_NaN();
  // The velocity scale of the flow: the relative divergence is max |∇·u| h_min / U.
  double reference_velocity_m_s = 1;
  double divergence_tolerance = 1e-11;  // relative, as above; sets the Poisson tolerance
  // Pressure-increment form (projection.cpp): the predictor carries the old pressure gradient and
  // the projection adds an increment, so the no-slip error the projection leaves on immersed
  // walls is O(dt δφ) and vanishes in a steady state. false: the non-incremental form.
  bool incremental_pressure = true;
  MultigridOptions poisson;
  // Throws InputError for values out of range, including a time step beyond the stability limit
  // of explicit (Adams–Bashforth 2) diffusion, ν dt Σ_d 4/h_d² ≤ 1.
  void Check(const Grid& grid) const;
};

struct StepStats {
  long step = -1;  // -1: no step taken
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double cfl = std::numeric_limits<double>::quiet_NaN();
  int poisson_cycles = -1;
  double poisson_residual = std::numeric_limits<double>::quiet_NaN();
  bool poisson_converged = false;
  double max_divergence = std::numeric_limits<double>::quiet_NaN();  // relative: max |∇·u| h_min / U
  bool finite = false;  // every velocity finite after the step
  double seconds_advection_diffusion = 0, seconds_poisson = 0, seconds_other = 0;
};

class FlowSolver {
 public:
  FlowSolver(const Grid& grid, const Boundaries& bc, const CfdOptions& options);

  // Stationary immersed bodies (not owned; must outlive the solver), or nullptr.
  void SetGhostCells(const GhostCells* ghost_cells) { ghost_cells_ = ghost_cells; }
  // Moving immersed bodies (not owned; immersed_boundary.h says when they are called), or nullptr.
  void SetMovingBoundary(const ImmersedBoundary* moving) { moving_ = moving; }
  const Grid& grid() const { return grid_; }
  const Boundaries& boundaries() const { return bc_; }
  const CfdOptions& options() const { return options_; }
  FlowState& state() { return state_; }
  const FlowState& state() const { return state_; }
  double time_s() const { return static_cast<double>(state_.step) * options_.dt_s; }

  // Makes the current velocity satisfy the boundary conditions and be divergence-free (for
  // initial conditions); φ receives the projection's potential.
  StepStats Project();
  // Advances one step of dt.
  StepStats Step();

 private:
  // INCREMENTAL: u* already carries −dt ∇φⁿ; solve for the increment δφ and add it to φ.
  StepStats ProjectAndMeasure(double t_s, double dt_s, bool incremental = false);
  Grid grid_;
  Boundaries bc_;
  CfdOptions options_;
  std::unique_ptr<PoissonSolver> poisson_;
  FlowState state_;
  Array3 explicit_[3], rhs_, dphi_;
  std::vector<double> inv_gap_[3], inv_width_[3];  // 1/gap (momentum.h) and 1/width of each axis
  const GhostCells* ghost_cells_ = nullptr;
  const ImmersedBoundary* moving_ = nullptr;
};

}  // namespace hoverlab::cfd
