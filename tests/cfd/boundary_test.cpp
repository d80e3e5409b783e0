// Inflow, convective outflow and the velocity patch: prescribed fluxes, a balanced box, and a
// divergence-free projection with them.
#include "sim/cfd/boundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/cfd/projection.h"

namespace hoverlab::cfd {
namespace {

Grid Channel() {
  Grid g;
  g.axis[0] = Axis(AxisSpec{0, 4, 32, false, {}}, "x");
  g.axis[1] = Axis(AxisSpec{-1, 1, 16, false, {}}, "y");
  g.axis[2] = Axis(AxisSpec{-1, 1, 16, true, {}}, "z");
  return g;
}

TEST(BoundaryTest, HalfSineAndStepWaveforms) {
  VelocityPatch p;
  p.peak_velocity_m_s = 2;
  p.start_s = 1;
  p.duration_s = 0.5;
  EXPECT_DOUBLE_EQ(p.Speed(0.99), 0);
  EXPECT_DOUBLE_EQ(p.Speed(1.25), 2);
  EXPECT_NEAR(p.Speed(1 + 0.5 / 6), 1.0, 1e-12);  // sin(π/6) = 1/2
  EXPECT_DOUBLE_EQ(p.Speed(1.5), 0);
  p.waveform = VelocityPatch::Waveform::kStep;
  EXPECT_DOUBLE_EQ(p.Speed(1.01), 2);
}

TEST(BoundaryTest, ChannelWithInflowAndConvectiveOutflowStaysBalancedAndDivergenceFree) {
  const Grid g = Channel();
  Boundaries bc;
  bc.face[0].type = BoundaryType::kInflow;
  bc.face[0].velocity_m_s = Eigen::Vector3d(1, 0, 0);
  bc.face[1].type = BoundaryType::kOutflow;
  bc.face[4].type = bc.face[5].type = BoundaryType::kPeriodic;
  bc.Check(g);
  CfdOptions options;
  options.kinematic_viscosity_m2_s = 0.02;
  options.dt_s = 0.02;
  FlowSolver solver(g, bc, options);
  solver.Project();
  for (int s = 0; s < 50; ++s) {
    const StepStats stats = solver.Step();
    ASSERT_TRUE(stats.finite && stats.poisson_converged);
    EXPECT_LT(stats.max_divergence, 1e-10);
    // Zero net flux to rounding of the 4 m³/s through the box.
    EXPECT_NEAR(NetOutflux(g, solver.state().vel), 0.0, 1e-12);
  }
  // The outflow carries the inflow: its mean is 1 m/s.
  double flux = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j) flux += solver.state().vel[0](32, j, k) * g.axis[1].width(j) * g.axis[2].width(k);
  EXPECT_NEAR(flux, 4.0, 1e-12);
}

TEST(BoundaryTest, VelocityPatchInjectsItsFluxThroughAWall) {
  const Grid g = Channel();
  Boundaries bc;
  bc.face[0].type = BoundaryType::kVelocityPatch;
  bc.face[0].patch.radius_m = 0.5;
  bc.face[0].patch.peak_velocity_m_s = 1.5;
  bc.face[0].patch.duration_s = 1;
  bc.face[0].patch.waveform = VelocityPatch::Waveform::kStep;
  bc.face[1].type = BoundaryType::kOutflow;
  bc.face[4].type = bc.face[5].type = BoundaryType::kPeriodic;
  bc.Check(g);
  Array3 vel[3] = {Array3(33, 16, 16), Array3(32, 17, 16), Array3(32, 16, 17)};
  SetBoundaryNormalVelocity(g, bc, 0.5, vel);
  // Flux through the patch: 1.5 m/s times the cells whose centres lie in the circle.
  double flux = 0, area = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j) {
      const double a = g.axis[1].width(j) * g.axis[2].width(k);
      flux += vel[0](0, j, k) * a;
      if (std::hypot(g.axis[1].center(j), g.axis[2].center(k)) <= 0.5) area += a;
    }
  EXPECT_NEAR(flux, 1.5 * area, 1e-12);
  EXPECT_NEAR(area, std::numbers::pi * 0.25, 0.1);  // the staircase circle
  EXPECT_NEAR(BalanceOutflow(g, bc, vel), -flux, 1e-12);
  EXPECT_NEAR(NetOutflux(g, vel), 0.0, 1e-12);
  Boundaries closed = bc;
  closed.face[1].type = BoundaryType::kWall;
  EXPECT_ANY_THROW(closed.Check(g));  // nowhere for the jet's volume to go
}

}  // namespace
}  // namespace hoverlab::cfd
