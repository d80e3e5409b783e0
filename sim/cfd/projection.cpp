// Incompressible Navier–Stokes by a fractional-step (projection) method on a staggered grid.
//
//   ∂u/∂t + ∇·(u u) = −∇p/ρ + ν∇²u,   ∇·u = 0,
//
// with H(u) = −∇·(u u) + ν∇²u (momentum.cpp) advanced explicitly by Adams–Bashforth 2 and the
// pressure by a projection (Chorin 1968; Kim & Moin 1985, here without the implicit viscous part):
//
//   1. predictor   u* = uⁿ + dt (3/2 Hⁿ − 1/2 Hⁿ⁻¹ − ∇φⁿ)     (forward Euler on the first step)
//                  with u*·n = u_b(tⁿ⁺¹) on the boundary, a balanced convective outflow, and the
//                  ghost-cell velocities of immersed bodies (ghost_cells.cpp, moving ones moving_body.cpp
//                  at the points immersed_boundary.h names; Mittal et al. 2008,
//                  J Comput Phys 227:4825, applied to u* and then projected over the whole box,
//                  as Tseng & Ferziger 2003 do);
//   2. pressure    ∇·∇δφ = ∇·u*/dt, zero normal gradient on bounded faces (multigrid.cpp);
//   3. corrector   uⁿ⁺¹ = u* − dt ∇δφ,  φⁿ⁺¹ = φⁿ + δφ,  and p ≈ ρφ.
//
// This is the pressure-increment form (van Kan 1986; Kim & Moin 1985 use it too). Its point here
// is the immersed wall: the corrector moves the ghost-point velocities by −dt ∇δφ, so the wall
// slips by O(dt ∇δφ), which goes to zero as the flow settles. The non-incremental form
// (CfdOptions::incremental_pressure = false: no −∇φⁿ in the predictor, solve for φ itself) leaves
// a slip of −dt ∂p/∂s along the wall even in a steady state, ≈ 1 % of U for the sphere case at
// dt = 0.0125 s, and measured C_D 1.022 there against 1.087.
//
// Because the projection operator is exactly divergence ∘ gradient of the staggered grid, uⁿ⁺¹
// is discretely divergence-free to dt times the Poisson residual. The velocity is second order in
// space (central differences on smoothly stretched grids) and in time (AB2 of the projected
// right-hand side); p is first order in time.
// Stability: the convective CFL below ≈ 0.5 and ν dt Σ 4/h² ≤ 1 (checked at the start).
#include "sim/cfd/projection.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "sim/cfd/diagnostics.h"
#include "sim/cfd/ghost_cells.h"
#include "sim/cfd/immersed_boundary.h"
#include "sim/cfd/momentum.h"

namespace hoverlab::cfd {
namespace {

// The periodic ghost layers of a cell-centred field (φ set by an initial condition has none).
void FillPeriodicCellGhosts(const Grid& grid, Array3& a) {
  for (int d = 0; d < 3; ++d) {
    if (!grid.axis[d].periodic()) continue;
    const int t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2, n = grid.n(d);
    for (int b = -1; b <= grid.n(t2); ++b)
      for (int c = -1; c <= grid.n(t1); ++c) {
        int lo[3], hi[3], from_lo[3], from_hi[3];
        lo[t1] = hi[t1] = from_lo[t1] = from_hi[t1] = c;
        lo[t2] = hi[t2] = from_lo[t2] = from_hi[t2] = b;
        lo[d] = -1, from_lo[d] = n - 1, hi[d] = n, from_hi[d] = 0;
        a(lo[0], lo[1], lo[2]) = a(from_lo[0], from_lo[1], from_lo[2]);
        a(hi[0], hi[1], hi[2]) = a(from_hi[0], from_hi[1], from_hi[2]);
      }
  }
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void CfdOptions::Check(const Grid& grid) const {
  if (!(density_kg_m3 > 0)) throw InputError("fluid.density_kg_m3: expected a positive number");
  if (!(kinematic_viscosity_m2_s >= 0)) throw InputError("fluid.kinematic_viscosity_m2_s: expected ≥ 0");
  if (!(dt_s > 0)) throw InputError("time.dt_s: expected a positive number");
  if (!(reference_velocity_m_s > 0)) throw InputError("reference.velocity_m_s: expected a positive number");
  if (!(divergence_tolerance > 0)) throw InputError("poisson.divergence_tolerance: expected a positive number");
  poisson.Check();
  double s = 0;
  for (int d = 0; d < 3; ++d)
    if (grid.n(d) > 1 || !grid.axis[d].periodic()) s += 4 / (grid.axis[d].min_width() * grid.axis[d].min_width());
  const double limit = 1 / (kinematic_viscosity_m2_s * s);
  if (dt_s > limit)
    throw InputError("time.dt_s: " + std::to_string(dt_s) + " s exceeds the explicit-diffusion stability limit " +
                     std::to_string(limit) + " s of this grid");
}

FlowSolver::FlowSolver(const Grid& grid, const Boundaries& bc, const CfdOptions& options)
    : grid_(grid), bc_(bc), options_(options), poisson_(MakePoissonSolver(grid, options.poisson)), state_(MakeFlowState(grid)) {
  for (int d = 0; d < 3; ++d) explicit_[d] = state_.vel[d];
  rhs_ = state_.phi;
  dphi_ = state_.phi;
}

StepStats FlowSolver::ProjectAndMeasure(double t_s, double dt_s, bool incremental) {
  auto start = std::chrono::steady_clock::now();
  Array3* vel = state_.vel;
  SetBoundaryNormalVelocity(grid_, bc_, t_s, vel);
  BalanceOutflow(grid_, bc_, vel);
  FillVelocityGhosts(grid_, bc_, vel);
  if (ghost_cells_) ghost_cells_->ImposeVelocity(vel);
  if (moving_) moving_->ImposeVelocity(vel);
  Divergence(grid_, vel, &rhs_);
  for (double& r : rhs_.values()) r /= dt_s;
  StepStats stats;
  stats.seconds_other = Seconds(start);

  start = std::chrono::steady_clock::now();
  const double h_min = grid_.min_width();
  const double tolerance = options_.divergence_tolerance * options_.reference_velocity_m_s / (h_min * dt_s);
  if (incremental) dphi_.Fill(0);  // from zero, so a restart needs only φ
  Array3& solved = incremental ? dphi_ : state_.phi;
  const PoissonSummary ps = poisson_->Solve(rhs_, &solved, tolerance);
  stats.poisson_cycles = ps.cycles;
  stats.poisson_residual = ps.residual;
  stats.poisson_converged = ps.converged;
  stats.seconds_poisson = Seconds(start);

  start = std::chrono::steady_clock::now();
  const Array3& phi = solved;
  for (int d = 0; d < 3; ++d) {
    const Axis& ad = grid_.axis[d];
    const int first = FirstUpdatedFace(ad);
    const std::ptrdiff_t sd = phi.stride(d);
    Array3& a = vel[d];
    int lo[3] = {0, 0, 0};
    lo[d] = first;
#pragma omp parallel for collapse(2) schedule(static) if (grid_.cells() >= kParallelCells)
    for (int k = lo[2]; k < grid_.n(2); ++k)
      for (int j = lo[1]; j < grid_.n(1); ++j)
        for (int i = lo[0]; i < grid_.n(0); ++i) {
          const int idx[3] = {i, j, k};
          const std::ptrdiff_t c = phi.index(i, j, k);
          a(i, j, k) -= dt_s * (phi.data()[c] - phi.data()[c - sd]) / ad.gap(idx[d]);
        }
  }
  if (incremental) {
    std::vector<double>& total = state_.phi.values();
    const std::vector<double>& increment = dphi_.values();
    for (std::size_t c = 0; c < total.size(); ++c) total[c] += increment[c];
  }
  FillVelocityGhosts(grid_, bc_, vel);
  stats.max_divergence = MaxAbsDivergence(grid_, vel) * h_min / options_.reference_velocity_m_s;
  stats.cfl = CflNumber(grid_, vel, options_.dt_s);
  stats.finite = std::isfinite(stats.cfl) && std::isfinite(stats.max_divergence);
  stats.seconds_other += Seconds(start);
  return stats;
}

StepStats FlowSolver::Project() {
  StepStats stats = ProjectAndMeasure(time_s(), options_.dt_s);
  stats.step = state_.step;
  stats.time_s = time_s();
  return stats;
}

StepStats FlowSolver::Step() {
  const double dt = options_.dt_s;
  auto start = std::chrono::steady_clock::now();
  Array3* vel = state_.vel;
  FillVelocityGhosts(grid_, bc_, vel);
  ComputeExplicitTerms(grid_, options_.kinematic_viscosity_m2_s, vel, explicit_);
  if (moving_ && state_.has_history) moving_->AdjustHistory(explicit_, state_.explicit_prev);
  AdvanceOutflow(grid_, bc_, dt, vel);
  const bool ab2 = state_.has_history;
  const bool incremental = options_.incremental_pressure;
  if (incremental) FillPeriodicCellGhosts(grid_, state_.phi);
  const Array3& phi = state_.phi;
  for (int d = 0; d < 3; ++d) {
    int lo[3] = {0, 0, 0};
    lo[d] = FirstUpdatedFace(grid_.axis[d]);
    Array3& a = vel[d];
    const Array3& h = explicit_[d];
    Array3& h_prev = state_.explicit_prev[d];
    const Axis& ad = grid_.axis[d];
    const std::ptrdiff_t sd = phi.stride(d);
#pragma omp parallel for collapse(2) schedule(static) if (grid_.cells() >= kParallelCells)
    for (int k = lo[2]; k < grid_.n(2); ++k)
      for (int j = lo[1]; j < grid_.n(1); ++j)
        for (int i = lo[0]; i < grid_.n(0); ++i) {
          const double hn = h(i, j, k);
          a(i, j, k) += ab2 ? dt * (1.5 * hn - 0.5 * h_prev(i, j, k)) : dt * hn;
          h_prev(i, j, k) = hn;
          if (incremental) {
            const int idx[3] = {i, j, k};
            const std::ptrdiff_t c = phi.index(i, j, k);
            a(i, j, k) -= dt * (phi.data()[c] - phi.data()[c - sd]) / ad.gap(idx[d]);
          }
        }
  }
  state_.has_history = true;
  const double seconds_explicit = Seconds(start);
  ++state_.step;
  StepStats stats = ProjectAndMeasure(time_s(), dt, incremental);
  stats.seconds_advection_diffusion = seconds_explicit;
  stats.step = state_.step;
  stats.time_s = time_s();
  return stats;
}

}  // namespace hoverlab::cfd
