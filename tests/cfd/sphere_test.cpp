// Sphere in a uniform stream at Re 100 (data/cases/sphere_re100.json: stretched grid, ghost-cell
// body, inflow and convective outflow): the drag coefficient, averaged over the last part of the
// run where the flow has settled, is within 5 % of C_D = 1.087 (Johnson & Patel 1999, J Fluid Mech
// 378:19, the bound). The flow at Re 100 is steady and axisymmetric, so the side forces
// vanish and C_D stops changing; both are checked so the comparison is with a steady state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/cfd/case_file.h"
#include "sim/cfd/ghost_cells.h"
#include "sim/cfd/projection.h"
#include "sim/cfd/surface_forces.h"

namespace hoverlab::cfd {
namespace {

TEST(SphereTest, Re100DragWithin5PercentOfJohnsonPatel) {
  const CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/sphere_re100.json");
  const Grid grid = c.MakeGrid();
  const std::vector<TriangleMesh> bodies = c.MakeBodies();
  const GhostCells ghosts(grid, bodies);
  FlowSolver solver(grid, c.boundaries, c.options);
  solver.SetGhostCells(&ghosts);
  SetInitialCondition(c, grid, &solver.state());
  solver.Project();
  const double q_area = 0.5 * c.options.density_kg_m3 * std::pow(c.options.reference_velocity_m_s, 2) *
                        c.reference_area_m2;
  // The mean over the last 20 % of the steps, sampled every 10 steps; the halves of that window
  // compared to show the drag no longer drifts.
  const long window = c.steps / 5, half = window / 2;
  double sum[2] = {0, 0}, side = 0, max_divergence = 0;
  int samples[2] = {0, 0};
  for (long s = 1; s <= c.steps; ++s) {
    const StepStats stats = solver.Step();
    ASSERT_TRUE(stats.finite) << "step " << s;
    max_divergence = std::max(max_divergence, stats.max_divergence);
    if (s <= c.steps - window || s % 10 != 0) continue;
    const SurfaceForces f = ComputeSurfaceForces(grid, solver.state(), bodies, c.options.density_kg_m3,
                                                 c.options.kinematic_viscosity_m2_s, c.moment_center_m);
    const int h = s <= c.steps - half ? 0 : 1;
    sum[h] += f.force_N.x() / q_area;
    ++samples[h];
    side = std::max({side, std::abs(f.force_N.y()) / q_area, std::abs(f.force_N.z()) / q_area});
  }
  ASSERT_GT(samples[0], 0);
  ASSERT_GT(samples[1], 0);
  const double early = sum[0] / samples[0], late = sum[1] / samples[1];
  const double cd = (sum[0] + sum[1]) / (samples[0] + samples[1]);
  std::printf("sphere Re 100: C_D %.4f (Johnson & Patel 1.087; %+.2f %%), window halves %.4f %.4f, max |C_side| "
              "%.2e, max divergence %.2e\n",
              cd, 100 * (cd / 1.087 - 1), early, late, side, max_divergence);
  EXPECT_NEAR(cd, 1.087, 0.05 * 1.087);
  EXPECT_LT(std::abs(late - early), 0.005 * cd);  // settled: the mean moves < 0.5 % across the window
  EXPECT_LT(side, 0.01);  // axisymmetric: no lift either way (1 % of the drag scale)
  // The case's Poisson tolerance (PROVENANCE.md): mass is conserved to this in every step.
  EXPECT_LE(max_divergence, c.options.divergence_tolerance * 1.0001);
}

}  // namespace
}  // namespace hoverlab::cfd
