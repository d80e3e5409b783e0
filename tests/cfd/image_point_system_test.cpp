// The ghost-point and fresh-point systems: solved to their tolerance on a thin plate two cells
// thick (where ghosts couple), the same field whatever the order of the rows, and the direct
// solve behind the sweeps' cap.
#include "sim/cfd/image_point_system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/ghost_cells.h"
#include "sim/cfd/moving_body.h"
#include "tests/cfd/box_shapes.h"
#include "tests/cfd/mirror_asymmetry.h"

namespace hoverlab::cfd {
namespace {



// Rows like the ghosts' (eight non-negative weights summing to one, some on the point itself, some
// on other points of the system, the rest on known nodes), strongly coupled: a wing's two sides.
std::vector<ImagePointRow> RandomRows(int n, int known, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> pick(0, n + known - 1);
  std::vector<ImagePointRow> rows(n);
  for (int i = 0; i < n; ++i) {
    ImagePointRow& r = rows[i];
    r.index = 3 * i;  // unknowns at multiples of 3, known nodes between them
    double sum = 0;
    for (int m = 0; m < 8; ++m) {
      const int q = pick(*rng);
      r.nodes[m] = m == 0 ? r.index : q < n ? 3 * q : 3 * (q - n) + 1;
      r.coef[m] = u(*rng);
      sum += r.coef[m];
    }
    for (double& c : r.coef) c /= sum;
    r.rhs = 2 * (u(*rng) - 0.5);
  }
  return rows;
}

std::vector<double> Field(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(3 * n + 3);
  for (double& x : v) x = u(*rng);
  return v;
}

// Four in-place sweeps in the rows' own order: what ImposeVelocity did before the systems were
// solved.
std::vector<double> FourSweeps(const std::vector<ImagePointRow>& rows, std::vector<double> v) {
  for (int sweep = 0; sweep < 4; ++sweep)
    for (const ImagePointRow& r : rows) {
      double others = 0, self = 0;
      for (int m = 0; m < 8; ++m) {
        if (r.nodes[m] == r.index)
          self += r.coef[m];
        else
          others += r.coef[m] * v[r.nodes[m]];
      }
      v[r.index] = (r.rhs - others) / (1 + self);
    }
  return v;
}

// Reversed or shuffled rows give the same field bit for bit (the sweeps run in index order), and
// it satisfies every equation to the tolerance (1e-12 of the largest value). Four sweeps in the
// rows' own order, as before, leave residuals of 1e-3 and fields that depend on the order.
TEST(ImagePointSystemTest, SolutionHoldsTheEquationsAndDoesNotDependOnTheOrderOfTheRows) {
  std::mt19937 rng(11);
  const int n = 400;
  const std::vector<ImagePointRow> rows = RandomRows(n, 200, &rng);
  const std::vector<double> start = Field(n, &rng);
  std::vector<ImagePointRow> reversed(rows.rbegin(), rows.rend()), shuffled = rows;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  std::vector<double> a = start, b = start, c = start;
  const ImagePointSystem system(rows);
  EXPECT_EQ(system.coupled_rows(), n);
  const ImagePointSolveSummary s = system.Solve(a.data());
  ImagePointSystem(reversed).Solve(b.data());
  ImagePointSystem(shuffled).Solve(c.data());
  EXPECT_TRUE(s.converged);
  EXPECT_FALSE(s.direct);
  EXPECT_LT(s.residual, 1e-12);
  EXPECT_LT(system.Residual(a.data()), 1e-12);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  const std::vector<double> forward = FourSweeps(rows, start), backward = FourSweeps(reversed, start);
  double order = 0;
  for (int i = 0; i < n; ++i) order = std::max(order, std::abs(forward[3 * i] - backward[3 * i]));
  EXPECT_GT(system.Residual(forward.data()), 1e-4);
  EXPECT_GT(order, 1e-4);
}

// With the cap below what the sweeps need, the sparse LU solves the system: the same solution, to
// round-off.
TEST(ImagePointSystemTest, DirectSolveBehindTheCapGivesTheSweptSolution) {
  std::mt19937 rng(5);
  const int n = 300;
  const ImagePointSystem system(RandomRows(n, 100, &rng));
  const std::vector<double> start = Field(n, &rng);
  std::vector<double> swept = start, direct = start;
  system.Solve(swept.data());
  ImagePointSolveOptions options;
  options.max_sweeps = 2;
  const ImagePointSolveSummary s = system.Solve(direct.data(), options);
  EXPECT_TRUE(s.direct);
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.residual, 1e-14);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(direct[3 * i], swept[3 * i], 1e-11);
}

// A wing-like plate two cells thick (0.125 on a grid of h = 1/16), tilted 30° about z and 20° about
// x, at rest (GhostCells) and rotating about its span (MovingGhostCells): its ghosts' image
// stencils hold other ghosts, and after ImposeVelocity every ghost equation holds to the
// tolerance (1e-12 of the largest velocity, a random field of order one and a wall speed below 1).
// A lone plate's coupling is acyclic (Jacobi spectral radius 0, so in-place sweeps in index order
// end after a few); the moth's, where wing roots sit inside the body, is not (moth_flow_test.cpp).
TEST(ImagePointSystemTest, ThinPlateGhostEquationsHoldAfterImposeVelocity) {
  const int n = 32;
  const Grid g = Box(n);
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX())).toRotationMatrix();
  TriangleMesh plate = BoxMesh(Eigen::Vector3d(-0.0625, -0.5, -0.6), Eigen::Vector3d(0.0625, 0.5, 0.6));
  TriangleMesh tilted = plate;
  for (Eigen::Vector3d& x : tilted.vertices) x = tilt * x;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  auto randomize = [&](FlowState* s) {
    for (int c = 0; c < 3; ++c)
      for (double& x : s->vel[c].values()) x = u(rng);
  };

  const GhostCells fixed(g, {tilted});
  FlowState at_rest = MakeFlowState(g);
  randomize(&at_rest);
  fixed.ImposeVelocity(at_rest.vel);
  MovingGhostCells moving(g, {plate});
  RigidMotion m;
  m.rotation = tilt;
  m.angular_velocity_rad_s = tilt * Eigen::Vector3d(0, 0.8, 0);
  m.velocity_m_s = Eigen::Vector3d(0.1, 0, -0.2);
  moving.Place({m}, nullptr);
  FlowState flapping = MakeFlowState(g);
  randomize(&flapping);
  moving.ImposeVelocity(flapping.vel);
  for (int c = 0; c < 3; ++c) {
    for (const ImagePointSystem* system : {&fixed.ghost_system(c), &moving.ghost_system(c)}) {
      EXPECT_GT(system->coupled_rows(), system->size() / 10) << c;
    }
    EXPECT_LT(fixed.ghost_system(c).Residual(at_rest.vel[c].data()), 1e-12) << c;
    EXPECT_LT(moving.ghost_system(c).Residual(flapping.vel[c].data()), 1e-12) << c;
  }
}

// A plate two cells thick spanning y ∈ [−0.47, 0.47] (its ends off the grid lines, where the ray parity nudges), pitched 25° about y, at rest and pitching about
// y while it moves in x and z: geometry and wall velocity are mirror-symmetric in y, so the ghost
// values of a mirror-symmetric field must be too, to the tolerance. (Four lexicographic in-place
// sweeps visit mirror ghosts in different orders relative to their coupled neighbours; they left
// asymmetries of the size of their residual.)
TEST(ImagePointSystemTest, MirrorSymmetricPlateKeepsAMirrorSymmetricField) {
  const int n = 32;
  const Grid g = Box(n);
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(0.44, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const TriangleMesh plate = BoxMesh(Eigen::Vector3d(-0.6, -0.47, -0.0625), Eigen::Vector3d(0.6, 0.47, 0.0625));
  TriangleMesh pitched = plate;
  for (Eigen::Vector3d& x : pitched.vertices) x = pitch * x;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  auto symmetric_field = [&]() {
    FlowState s = MakeFlowState(g);
    for (int c = 0; c < 3; ++c) {
      Array3& a = s.vel[c];
      for (int k = 0; k < a.n(2); ++k)
        for (int j = 0; 2 * j < a.n(1); ++j)
          for (int i = 0; i < a.n(0); ++i) {
            const int jm = a.n(1) - 1 - j;
            a(i, j, k) = jm == j && c == 1 ? 0 : u(rng);
            a(i, jm, k) = (c == 1 ? -1 : 1) * a(i, j, k);
          }
    }
    return s;
  };
  FlowState at_rest = symmetric_field(), pitching = symmetric_field();
  ASSERT_EQ(MirrorAsymmetry(at_rest.vel), 0);
  const GhostCells fixed(g, {pitched});
  fixed.ImposeVelocity(at_rest.vel);
  MovingGhostCells moving(g, {plate});
  RigidMotion m;
  m.rotation = pitch;
  m.angular_velocity_rad_s = Eigen::Vector3d(0, 1.5, 0);
  m.velocity_m_s = Eigen::Vector3d(0.3, 0, -0.4);
  moving.Place({m}, nullptr);
  moving.ImposeVelocity(pitching.vel);
  EXPECT_GT(fixed.ghost_system(0).coupled_rows(), 0);
  EXPECT_LT(MirrorAsymmetry(at_rest.vel), 1e-11);
  EXPECT_LT(MirrorAsymmetry(pitching.vel), 1e-11);
}

}  // namespace
}  // namespace hoverlab::cfd
