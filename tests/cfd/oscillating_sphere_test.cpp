// Validation of moving immersed boundaries: a sphere oscillating in line, x(t) = −A cos ωt, in
// fluid at rest in a closed box. Two checks:
//
// 1. Smoothness. The sphere crosses grid lines all the time (A = 2 cells); a sharp-interface
//    method that mishandles fresh and dead points shows spikes in the force history at those
//    crossings. A smooth force of amplitude F̂ sampled every dt changes by at most F̂ ω dt per step
//    (plus its harmonics); we bound the largest step-to-step change and the part that no low
//    harmonic explains (the high-frequency content) by small fractions of F̂.
//
// 2. Amplitude and phase against the unsteady Stokes solution for an oscillating sphere (Stokes
//    1851; Landau & Lifshitz, Fluid Mechanics §24, problem 5): for velocity U(t) the fluid exerts
//      F = −6πμR (1 + R/δ) U − 3πR² ρ δ (1 + 2R/(9δ)) dU/dt,   δ = √(2ν/ω),
//    a drag in phase with the velocity and an added-mass + Basset part in phase with the
//    acceleration (its δ → 0 limit is the potential-flow added mass ⅔πR³ρ).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/dense_solvers.h"
#include "sim/cfd/body_meshes.h"
#include "sim/cfd/moving_body.h"
#include "sim/cfd/moving_surface_forces.h"
#include "sim/cfd/projection.h"

namespace hoverlab::cfd {
namespace {

constexpr double kPi = std::numbers::pi;

struct SphereRun {
  std::vector<double> t, fx;
  double poisson_cycles = 0;  // mean per step
  double omega = 0, velocity_amplitude = 0;
  double stokes_in_phase = 0, stokes_quadrature = 0;  // coefficients of sin ωt (∝ U) and cos ωt (∝ dU/dt)
  int steps_per_period = 0, fine_cells_per_radius = 0;
};

SphereRun RunOscillatingSphere(int fine_cells_per_radius, int periods, int steps_per_period) {
  const double R = 1, rho = 1, period = 1, omega = 2 * kPi / period;
  const double delta = 0.4 * R;  // Stokes layer: R/δ = 2.5
  const double nu = delta * delta * omega / 2;
  const double A = 0.25 * R;
  const double h = R / fine_cells_per_radius;
  Grid grid;
  for (int d = 0; d < 3; ++d) {
    AxisSpec a{-10 * R, 10 * R, 0, false, {}};
    a.stretching.type = Stretching::Type::kFocused;
    a.stretching.fine_min_m = -1.5 * R;
    a.stretching.fine_max_m = 1.5 * R;
    a.stretching.fine_cells = static_cast<int>(std::lround(3 * R / h));
    a.cells = 2 * a.stretching.fine_cells;
    grid.axis[d] = Axis(a, "axis");
  }
  Boundaries bc;  // walls at rest, 10 R away: confinement raises the added mass by O((R/10R)³)
  CfdOptions options;
  options.density_kg_m3 = rho;
  options.kinematic_viscosity_m2_s = nu;
  options.dt_s = period / steps_per_period;
  options.reference_velocity_m_s = A * omega;
  options.divergence_tolerance = 1e-7;   // max |∇·u| h / U: far below the discretisation error
  options.incremental_pressure = false;  // as moving bodies run (moth_flow.h: ForMovingBodies)
  options.Check(grid);
  FlowSolver solver(grid, bc, options);
  MovingGhostCells ib(grid, {Icosphere(Eigen::Vector3d::Zero(), R, 4)});
  solver.SetMovingBoundary(&ib);
  auto motion = [&](double t) {
    RigidMotion m;
    m.origin_m.x() = -A * std::cos(omega * t);
    m.velocity_m_s.x() = A * omega * std::sin(omega * t);
    m.acceleration_m_s2.x() = A * omega * omega * std::cos(omega * t);
    return m;
  };
  ib.Place({motion(0)}, nullptr);
  solver.Project();
  SphereRun run;
  run.omega = omega;
  run.velocity_amplitude = A * omega;
  run.steps_per_period = steps_per_period;
  run.fine_cells_per_radius = fine_cells_per_radius;
  const double mu = rho * nu;
  run.stokes_in_phase = -6 * kPi * mu * R * (1 + R / delta) * A * omega;
  run.stokes_quadrature = -3 * kPi * R * R * rho * delta * (1 + 2 * R / (9 * delta)) * A * omega * omega;
  for (int n = 0; n < periods * steps_per_period; ++n) {
    const double t_next = (n + 1) * options.dt_s;
    ib.Place({motion(t_next)}, &solver.state());
    const StepStats s = solver.Step();
    EXPECT_TRUE(s.finite);
    const auto f = ComputeMovingSurfaceForces(grid, solver.state(), ib.surfaces_in_lab(), ib.motions(), rho, nu,
                                              Eigen::Vector3d::Zero());
    run.t.push_back(s.time_s);
    run.fx.push_back(f[0].force_N.x());
    run.poisson_cycles += s.poisson_cycles / static_cast<double>(periods * steps_per_period);
  }
  return run;
}

// Least squares over the last period: F ≈ c₀ + Σ_{k=1..4} (s_k sin kωt + c_k cos kωt).
struct HarmonicFit {
  Eigen::VectorXd coefficients;  // c0, s1, c1, s2, c2, ...
  double residual_rms = 0;
  double max_step_change = 0;
};

HarmonicFit FitLastPeriod(const SphereRun& run, int harmonics) {
  const int n = run.steps_per_period, first = static_cast<int>(run.t.size()) - n;
  Eigen::MatrixXd a(n, 1 + 2 * harmonics);
  Eigen::VectorXd b(n);
  for (int r = 0; r < n; ++r) {
    const double t = run.t[first + r];
    a(r, 0) = 1;
    for (int k = 1; k <= harmonics; ++k) {
      a(r, 2 * k - 1) = std::sin(k * run.omega * t);
      a(r, 2 * k) = std::cos(k * run.omega * t);
    }
    b[r] = run.fx[first + r];
  }
  HarmonicFit fit;
  fit.coefficients = LeastSquares(a, b).x;
  fit.residual_rms = std::sqrt((a * fit.coefficients - b).squaredNorm() / n);
  for (int r = first + 1; r < static_cast<int>(run.t.size()); ++r)
    fit.max_step_change = std::max(fit.max_step_change, std::abs(run.fx[r] - run.fx[r - 1]));
  return fit;
}

struct Measured {
  double amplitude_ratio, phase_error_deg, residual, max_step;  // residual, max_step relative to F̂
};

Measured Measure(const SphereRun& run) {
  const HarmonicFit fit = FitLastPeriod(run, 4);
  const double s1 = fit.coefficients[1], c1 = fit.coefficients[2];
  const double amplitude = std::hypot(s1, c1);
  Measured m;
  m.amplitude_ratio = amplitude / std::hypot(run.stokes_in_phase, run.stokes_quadrature);
  m.phase_error_deg = (std::atan2(c1, s1) - std::atan2(run.stokes_quadrature, run.stokes_in_phase)) * 180 / kPi;
  m.residual = fit.residual_rms / amplitude;
  m.max_step = fit.max_step_change / amplitude;
  std::printf(
      "R/h %d: with U %.4g (Stokes %.4g), with dU/dt %.4g (Stokes %.4g): amplitude %.4f of Stokes, phase "
      "%+.2f deg; residual after 4 harmonics %.4f, largest step change %.4f of the amplitude (a sinusoid: "
      "%.4f); %.1f Poisson cycles per step\n",
      run.fine_cells_per_radius, s1, run.stokes_in_phase, c1, run.stokes_quadrature, m.amplitude_ratio,
      m.phase_error_deg, m.residual, m.max_step, 2 * kPi / run.steps_per_period, run.poisson_cycles);
  return m;
}

// R/h = 6 and 8 (h the fine spacing; δ/h = 2.4 and 3.2), each at a time step just inside the
// explicit-diffusion limit (217 and 386 steps per period), three periods: the start from rest
// (an impulsive acceleration) leaves a transient that has decayed by the third, which is fitted.
TEST(OscillatingSphereTest, ForceIsSmoothAndConvergesToTheUnsteadyStokesSolution) {
  const Measured coarse = Measure(RunOscillatingSphere(6, 3, 240));
  const Measured fine = Measure(RunOscillatingSphere(8, 3, 400));
  // Smoothness at R/h = 8. Measured: 0.76 % rms after 4 harmonics, largest step 5.2 % of F̂
  // (a smooth sinusoid at 400 steps: 1.6 %). This is the level sharp-interface methods show
  // without a cut-cell mass correction (Seo & Mittal 2011, J Comput Phys 230:7347, report spurious
  // oscillations of a few per cent); the bounds leave room for that level only, not for the
  // larger, resolution-independent jumps a mishandled fresh point or stale history would add (not
  // measured here). The spikes must also shrink with the grid (1.15 % rms at R/h = 6).
  EXPECT_LT(fine.residual, 0.02);
  EXPECT_LT(fine.max_step, 0.08);
  EXPECT_LT(fine.residual, coarse.residual);
  // Amplitude and phase. Measured: 0.894 (R/h = 6) and 0.932 (R/h = 8) of the Stokes amplitude,
  // phase −2.6° and −1.4°, converging at order ≈ 1.5 (the ghost-cell wall is second order in h but the Stokes
  // layer, δ = 3.2 h, is under-resolved and the surface probes sit 1.5, 3 and 4.5 h out); other
  // errors are small: confinement by the walls at 10 R adds O((1/10)³) to the added mass, the
  // amplitude A = R/4 makes the first harmonic's nonlinear correction O((A/R)²) of the smaller
  // advective part (Re = U₀ D/ν = 6.2).
  EXPECT_NEAR(fine.amplitude_ratio, 1.0, 0.10);
  EXPECT_LT(std::abs(fine.amplitude_ratio - 1), std::abs(coarse.amplitude_ratio - 1));
  EXPECT_LT(std::abs(fine.phase_error_deg), 5.0);
}

}  // namespace
}  // namespace hoverlab::cfd
