// Validation of the explicit rigid-body coupling: a free sphere launched through fluid at rest in
// a triply periodic box. Nothing outside acts on body + fluid, so their total momentum
//   P = m U + ρ Σ_fluid u dV
// must stay what it was after the start: the drag that slows the body (its surface integral,
// moving_surface_forces.h, fed to the body by rigid_body_coupling.h) must reappear as momentum of
// the fluid (which the flow solver receives only through the ghost-cell values of the moving
// wall). The two are independent discretisations of the same exchange, so this checks the sign,
// frame and timing of the coupling and the force integration together.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/cfd/body_meshes.h"
#include "tests/cfd/box_shapes.h"
#include "sim/cfd/moving_body.h"
#include "sim/cfd/moving_surface_forces.h"
#include "sim/cfd/projection.h"
#include "sim/cfd/rigid_body_coupling.h"

namespace hoverlab::cfd {
namespace {

// ρ Σ u_x dV over the x-faces that are fluid (periodic: faces 0 … n − 1).
double FluidMomentumX(const Grid& grid, const FlowState& state, const MovingGhostCells& ib, double rho) {
  const Array3& u = state.vel[0];
  const std::vector<std::uint8_t>& solid = ib.solid(0);
  double p = 0;
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i)
        if (!solid[u.index(i, j, k)])
          p += u(i, j, k) * grid.axis[0].gap(i) * grid.axis[1].width(j) * grid.axis[2].width(k);
  return rho * p;
}

// R/h = 6, box 6R (solid fraction 1.9 %), Re = U D/ν = 20, density ratio 4 (the added mass is
// 1/8 of the body's mass: the explicit coupling is stable), 100 steps of CFL 0.12 over which the
// sphere loses about a third of its momentum to the fluid.
TEST(CoupledSphereTest, MomentumOfBodyAndFluidIsConserved) {
  const double R = 1, rho = 1, nu = 0.1, U0 = 1, dt = 0.02;
  const int n = 36;
  const Grid grid = PeriodicCube(3 * R, n);
  const Boundaries bc = PeriodicBoundaries();
  CfdOptions options;
  options.density_kg_m3 = rho;
  options.kinematic_viscosity_m2_s = nu;
  options.dt_s = dt;
  options.reference_velocity_m_s = U0;
  options.divergence_tolerance = 1e-8;
  options.incremental_pressure = false;  // as moving bodies run (moth_flow.h: ForMovingBodies)
  options.Check(grid);
  FlowSolver solver(grid, bc, options);
  MovingGhostCells ib(grid, {Icosphere(Eigen::Vector3d::Zero(), R, 3)});
  solver.SetMovingBoundary(&ib);
  FreeBody3Dof body;
  body.mass_kg = 4 * rho * 4.0 / 3 * std::numbers::pi * R * R * R;
  body.pitch_inertia_kg_m2 = 0.4 * body.mass_kg * R * R;
  body.velocity_m_s = Eigen::Vector2d(U0, 0);
  auto motion = [&] {
    RigidMotion m;
    m.origin_m = Eigen::Vector3d(body.position_m.x(), 0, body.position_m.y());
    m.velocity_m_s = Eigen::Vector3d(body.velocity_m_s.x(), 0, body.velocity_m_s.y());
    m.acceleration_m_s2 = Eigen::Vector3d(body.acceleration_m_s2.x(), 0, body.acceleration_m_s2.y());
    m.angular_velocity_rad_s = Eigen::Vector3d(0, -body.pitch_rate_rad_s, 0);
    m.rotation = PitchRotation(body.pitch_rad);
    return m;
  };
  auto forces = [&] {
    return ComputeMovingSurfaceForces(grid, solver.state(), ib.surfaces_in_lab(), ib.motions(), rho, nu,
                                      ib.motions()[0].origin_m)[0];
  };
  ib.Place({motion()}, nullptr);
  solver.Project();  // the start: the fluid takes the potential flow of the moving sphere
  const double p0 = body.mass_kg * body.velocity_m_s.x() + FluidMomentumX(grid, solver.state(), ib, rho);
  SurfaceForces f = forces();
  double max_drift = 0;
  for (int step = 0; step < 100; ++step) {
    body.Step(Eigen::Vector2d(f.force_N.x(), f.force_N.z()), -f.moment_Nm.y(), dt);
    ib.Place({motion()}, &solver.state());
    ASSERT_TRUE(solver.Step().finite);
    f = forces();
    const double p = body.mass_kg * body.velocity_m_s.x() + FluidMomentumX(grid, solver.state(), ib, rho);
    max_drift = std::max(max_drift, std::abs(p - p0));
  }
  const double exchanged = body.mass_kg * (U0 - body.velocity_m_s.x());
  std::printf("body momentum %.4g -> %.4g; exchanged %.4g; largest drift of the total %.3g (%.3g of the exchange)\n",
              body.mass_kg * U0, body.mass_kg * body.velocity_m_s.x(), exchanged, max_drift, max_drift / exchanged);
  // The sphere slows (drag of order ½ρU²πR² C_D, C_D ≈ 2.7 at Re 20, over t = 2: ~ 1/3 of m U0).
  EXPECT_GT(exchanged, 0.15 * body.mass_kg * U0);
  EXPECT_LT(exchanged, 0.6 * body.mass_kg * U0);
  // Body and fluid agree on what was exchanged to within the accuracy of the surface force at
  // R/h = 6 (the oscillating sphere's amplitude is 11 % low there; measured drift here: 8 %) and the staircase jitter
  // of the fluid sum as points change side (~1 % of the exchange).
  EXPECT_LT(max_drift / exchanged, 0.15);
  // Symmetry: nothing pushes the sphere sideways or pitches it.
  EXPECT_LT(std::abs(body.velocity_m_s.y()), 1e-3 * U0);
  EXPECT_LT(std::abs(body.pitch_rate_rad_s), 1e-3);
}

}  // namespace
}  // namespace hoverlab::cfd
