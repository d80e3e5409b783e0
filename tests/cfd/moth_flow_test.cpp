// The flying moth's time loop: the tiny free moth of tests/data (24³, 80 steps per wingbeat,
// neurosensory controller, started 10° nose-up) flown for one wingbeat with the longitudinal
// coupling (dof 3) and with the body free in space (dof 6); about a second for both.
#include "sim/cfd/moth_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/cfd/case_file.h"
#include "tests/cfd/mirror_asymmetry.h"

namespace hoverlab::cfd {
namespace {

const std::string kTinyCase = std::string(HOVERLAB_DATA_DIR) + "/../tests/data/moth_tiny_case.json";

std::vector<MothStepRecord> Fly(int dof, int steps, const Eigen::Vector2d& hinge_velocity = Eigen::Vector2d::Zero()) {
  CfdCase c = LoadCfdCase(kTinyCase);
  c.moth->dof = dof;
  c.moth->velocity_m_s = hinge_velocity;
  const MothModel model = LoadMothModel(c.moth->model_path);
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, model, *c.moth);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();
  std::vector<MothStepRecord> records;
  for (int n = 0; n < steps; ++n) records.push_back(flow.Step());
  return records;
}

// The ghost equations of the tiny moth couple in cycles: the Jacobi spectral radius is 0.5–0.8
// (0.78 the largest over a wingbeat; 0.70 in the 64³ hover case), so the four in-place sweeps used before left residuals up to
// 0.13 m/s (14 % of the wall speed). Solved, every equation holds to 1e-12 of the system's largest
// value (velocities of a few m/s).
TEST(MothFlowTest, GhostEquationsOfTheTinyMothHoldAfterImposeVelocity) {
  CfdCase c = LoadCfdCase(kTinyCase);
  const MothModel model = LoadMothModel(c.moth->model_path);
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, model, *c.moth);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();  // the projection's correction leaves the ghosts' equations: impose them again
  Array3 vel[3] = {flow.solver().state().vel[0], flow.solver().state().vel[1], flow.solver().state().vel[2]};
  flow.bodies().ImposeVelocity(vel);
  double rho = 0;
  for (int k = 0; k < 3; ++k) {
    const ImagePointSystem& system = flow.bodies().ghost_system(k);
    rho = std::max(rho, system.JacobiSpectralRadius());
    EXPECT_EQ(system.WeakRows(), 0);
    EXPECT_LT(system.Residual(vel[k].data()), 1e-11) << k;
  }
  EXPECT_GT(rho, 0.4);
}

// The tiny moth as placed at the start: its solid flags, and the ghost and solid values it
// imposes on a field at rest, are mirror images in y.
TEST(MothFlowTest, TinyMothPlacementIsMirrorSymmetric) {
  CfdCase c = LoadCfdCase(kTinyCase);
  c.moth->dof = 3;
  const MothModel model = LoadMothModel(c.moth->model_path);
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, model, *c.moth);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();
  Array3 vel[3] = {flow.solver().state().vel[0], flow.solver().state().vel[1], flow.solver().state().vel[2]};
  for (int k = 0; k < 3; ++k) {
    const std::vector<std::uint8_t>& solid = flow.bodies().solid(k);
    long mismatches = 0;
    const Array3& a = vel[k];
    for (int z = 0; z < a.n(2); ++z)
      for (int y = 0; y < a.n(1); ++y)
        for (int x = 0; x < a.n(0); ++x) mismatches += solid[a.index(x, y, z)] != solid[a.index(x, a.n(1) - 1 - y, z)];
    EXPECT_EQ(mismatches, 0) << k;
    for (double& v : vel[k].values()) v = 0;
  }
  flow.bodies().ImposeVelocity(vel);
  std::printf("imposed on a field at rest: asymmetry %.3g m/s of max |u| %.3g m/s\n", MirrorAsymmetry(vel),
              LargestComponent(vel));
  for (int k = 0; k < 3; ++k) {
    Array3 one[3] = {vel[0], vel[1], vel[2]};
    for (int o = 0; o < 3; ++o)
      if (o != k) for (double& v : one[o].values()) v = 0;
    std::printf("  component %d: %.3g m/s\n", k, MirrorAsymmetry(one));
  }
  EXPECT_LT(MirrorAsymmetry(vel), 1e-12 * LargestComponent(vel));
}

// The longitudinal (3DoF) tiny moth keeps its body in the plane y = 0 and flaps its wings as
// mirror images, on a grid whose faces are mirror images to the bit (grid.cpp), so its flow must
// be mirror-symmetric: |u(x, y, z) − M u(x, −y, z)|, M = diag(1, −1, 1), relative to max |u|. The
// ghost and fresh equations are (ties, moving_body.h); what is left is the Poisson solve, whose
// sweeps are not mirror-symmetric and which stops at its tolerance: over the wingbeat the
// asymmetry is 2.4e-7 at the case's 1e-6, 2.0e-10 at 1e-9 and 7e-13 (round-off) at 1e-12
// (measured; before the owner of a point inside several parts was its nearest part, 0.18 after
// the start and up to 0.4). Held here for 20 steps at 1e-12: below 1e-11, so a source of
// asymmetry of any size shows.
TEST(MothFlowTest, TinyMothFlowStaysMirrorSymmetric) {
  CfdCase c = LoadCfdCase(kTinyCase);
  c.moth->dof = 3;
  c.options.divergence_tolerance = 1e-12;
  const MothModel model = LoadMothModel(c.moth->model_path);
  const Grid grid = c.MakeGrid();
  for (int j = 0; j <= grid.n(1); ++j) ASSERT_EQ(grid.axis[1].face(j), -grid.axis[1].face(grid.n(1) - j));
  MothFlow flow(grid, c.boundaries, c.options, model, *c.moth);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();
  const Array3* vel = flow.solver().state().vel;
  const double weight = model.total_mass_kg * model.gravity_m_s2;
  double worst = MirrorAsymmetry(vel) / LargestComponent(vel), side_force = 0;
  std::printf("after the start: asymmetry %.3g of max |u| %.3g m/s\n", worst, LargestComponent(vel));
  for (int n = 1; n <= 20; ++n) {
    const MothStepRecord r = flow.Step();
    worst = std::max(worst, MirrorAsymmetry(vel) / LargestComponent(vel));
    side_force = std::max(side_force, std::abs(r.force_N.y()) / weight);
  }
  std::printf("20 steps: asymmetry up to %.3g of max |u| (%.3g m/s now), |Fy|/W up to %.3g\n", worst,
              LargestComponent(vel), side_force);
  EXPECT_LT(worst, 1e-11);
  EXPECT_LT(side_force, 1e-11);
}

// In symmetric flight the 6DoF moth is the 3DoF one up to the flow's mirror asymmetry: the grid
// (to the bit), the meshes (the right wing the left one mirrored), the inside/outside flags and the
// ghost and fresh equations (ties, moving_body.h) are mirror-symmetric, and what is left is the
// Poisson solve stopping at this case's tolerance, 1e-6 (TinyMothFlowStaysMirrorSymmetric). That
// is what the bounds hold, at about three times the values measured (printed): |F_y| below
// 5e-7 W (measured 1.44e-7; 1.8e-8 at step 1), roll below 5e-9 rad (1.6e-9) and yaw below 2e-9 rad
// (5.1e-10), the hinge's sideways drift below 1.5e-11 m (4.5e-12), and the longitudinal path
// within 3e-12 rad (8.2e-13) and 2e-9 cells (6.7e-10), the force within 2e-7 W (6.3e-8) and the
// control torque within 5e-12 of its peak (1.7e-12) of the 3DoF one, while the 3DoF body pitches by
// 5°. (Before points inside several parts were owned by their nearest part, F_y was 0.02 W at
// step 1 and up to 0.3 W, roll 0.12°.) The dynamics, placement and a sphere in the flow are
// checked with loads held symmetric in rigid_body_coupling_test.cpp.
TEST(MothFlowTest, SixDofMothInTheTinyCaseFliesTheThreeDofPath) {
  const int steps = 80;
  const std::vector<MothStepRecord> three = Fly(3, steps), six = Fly(6, steps);
  const CfdCase c = LoadCfdCase(kTinyCase);
  const MothModel model = LoadMothModel(c.moth->model_path);
  const double weight = model.total_mass_kg * model.gravity_m_s2;
  double side_force = 0, first_side_force = 0, roll = 0, yaw = 0, hinge_y = 0;
  double position = 0, angle = 0, force = 0, torque = 0, largest_torque = 0, mean_side_force = 0;
  for (int n = 0; n < steps; ++n) {
    const MothPlacement& a = three[n].placement_now;
    const MothPlacement& b = six[n].placement_now;
    ASSERT_TRUE(b.body_frame.has_value());
    ASSERT_FALSE(a.body_frame.has_value());
    const BodyAttitude attitude = BodyAttitudeOf(b.body_frame->rotation);
    side_force = std::max(side_force, std::abs(six[n].force_N.y()) / weight);
    if (n == 0) first_side_force = side_force;
    roll = std::max(roll, std::abs(attitude.roll_rad));
    yaw = std::max(yaw, std::abs(attitude.yaw_rad));
    hinge_y = std::max(hinge_y, std::abs(b.hinge_m.y()));
    position = std::max(position, (a.hinge_m - b.hinge_m).cwiseAbs().maxCoeff() / c.MakeGrid().min_width());
    angle = std::max({angle, std::abs(a.body_pitch_rad - b.body_pitch_rad), std::abs(a.stroke_plane_rad - b.stroke_plane_rad)});
    force = std::max(force, (three[n].force_N - six[n].force_N).norm() / weight);
    torque = std::max(torque, std::abs(three[n].control_torque_Nm - six[n].control_torque_Nm));
    largest_torque = std::max(largest_torque, std::abs(three[n].control_torque_Nm));
    mean_side_force += six[n].force_N.y() / weight / steps;
  }
  const MothPlacement& end = three.back().placement_now;
  std::printf("3DoF after one wingbeat: theta_b %.3f deg, beta %.3f deg, hinge (%.3g, %.3g) mm; |T_C| up to %.3g N m\n",
              end.body_pitch_rad * 180 / std::numbers::pi, end.stroke_plane_rad * 180 / std::numbers::pi,
              end.hinge_m.x() * 1e3, end.hinge_m.z() * 1e3, largest_torque);
  std::printf("6DoF lateral: |Fy|/W up to %.3g (step 1: %.3g, wingbeat mean %.3g), roll %.3g rad, yaw %.3g rad, "
              "hinge y %.3g m\n",
              side_force, first_side_force, mean_side_force, roll, yaw, hinge_y);
  std::printf("6DoF - 3DoF: hinge %.3g cells, pitch angles %.3g rad, force %.3g W, control torque %.3g of its peak\n",
              position, angle, force, torque / largest_torque);
  EXPECT_GT(std::abs(end.body_pitch_rad - (model.body_pitch_rad + 10 * std::numbers::pi / 180)), 0.05);  // it moved
  EXPECT_LT(side_force, 5e-7);
  EXPECT_LT(first_side_force, 5e-8);
  EXPECT_LT(roll, 5e-9);
  EXPECT_LT(yaw, 2e-9);
  EXPECT_LT(hinge_y, 1.5e-11);
  EXPECT_LT(angle, 3e-12);
  EXPECT_LT(position, 2e-9);
  EXPECT_LT(force, 2e-7);
  EXPECT_LT(torque, 5e-12 * largest_torque);
  // The lateral columns' source: the record's 3D loads are the parts' sums.
  const MothStepRecord& r = six.back();
  EXPECT_LT((r.loads6.force_in_lab_N - r.force_N).norm(), 1e-15);
  EXPECT_LT((r.loads6.wing_moment_in_lab_Nm - r.parts[kMothLeftWing].moment_Nm - r.parts[kMothRightWing].moment_Nm).norm(),
            1e-18);
}

// Released moving ("velocity_m_s" of a free moth): the first placement's hinge velocity is the
// given one in both couplings, the hinge's first step is v dt plus the O(dt²) of the accelerations,
// and the 6DoF body still flies the 3DoF path (as above, to the same bounds' order).
TEST(MothFlowTest, AFreeMothReleasedMovingStartsAtItsVelocityInBothCouplings) {
  const CfdCase c = LoadCfdCase(kTinyCase);
  const Eigen::Vector2d v(0.12, 0.04);
  const std::vector<MothStepRecord> three = Fly(3, 10, v), six = Fly(6, 10, v), rest = Fly(3, 10);
  for (int dof : {3, 6}) {
    CfdCase moving = c;
    moving.moth->dof = dof;
    moving.moth->velocity_m_s = v;
    const MothFlow flow(c.MakeGrid(), c.boundaries, c.options, LoadMothModel(c.moth->model_path), *moving.moth);
    EXPECT_LT((flow.placement().hinge_velocity_m_s - v).norm(), 1e-15) << dof;
    EXPECT_LT((flow.placement().hinge_m - c.moth->hinge_m).norm(), 1e-15) << dof;
  }
  const double dt = c.options.dt_s;
  // Against the same moth released at rest: the hinges part at v t, to the small differences of
  // the accelerations (the wall velocities differ by v: 0.3 % of the wings' speed).
  for (int n = 0; n < 10; ++n) {
    const double t = (n + 1) * dt;
    const Eigen::Vector3d d = three[n].placement_now.hinge_m - rest[n].placement_now.hinge_m;
    EXPECT_NEAR(d.x(), v.x() * t, 0.05 * v.x() * t) << n;
    EXPECT_NEAR(d.z(), v.y() * t, 0.05 * v.y() * t) << n;
    EXPECT_LT((three[n].placement_now.hinge_m - six[n].placement_now.hinge_m).norm(), 1e-9 * c.MakeGrid().min_width());
  }
}

}  // namespace
}  // namespace hoverlab::cfd
