// Moving immersed bodies: rigid-motion kinematics, nearest-point queries, and the ghost, solid and
// fresh-point values of a moving wall.
#include "sim/cfd/moving_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/cfd/body_meshes.h"
#include "sim/cfd/closest_point.h"
#include "sim/cfd/rigid_motion.h"
#include "sim/cfd/triangle_bvh.h"
#include "tests/cfd/box_shapes.h"

namespace hoverlab::cfd {
namespace {

Eigen::Matrix3d RotationZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// A parent spinning about z at a steady rate while its origin moves on a circle, carrying a child
// that rotates about its own x axis at an accelerating rate and slides along the parent's y.
RigidMotion ParentPose(double t) {
  RigidMotion m;
  m.rotation = RotationZ(0.7 * t);
  m.origin_m = Eigen::Vector3d(std::cos(2 * t), std::sin(2 * t), 0.3 * t * t);
  return m;
}
RigidMotion ChildPose(double t) {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(0.5 * t * t, Eigen::Vector3d::UnitX()).toRotationMatrix();
  m.origin_m = Eigen::Vector3d(0.2, std::sin(3 * t), 0);
  return m;
}

// Composing the analytic derivatives of parent and child must equal differentiating the composed
// pose; the central differences (h = 1e-4) are accurate to ~h² ≈ 1e-8 times the rates squared.
TEST(MovingBodyTest, ComposedMotionMatchesTheDerivativesOfTheComposedPose) {
  const double t = 0.37, h = 1e-4;
  const RigidMotion parent = DifferentiatePose(ParentPose, t, h);
  const RigidMotion child = DifferentiatePose(ChildPose, t, h);
  const RigidMotion composed = Compose(parent, child);
  const RigidMotion direct = DifferentiatePose([](double s) { return Compose(ParentPose(s), ChildPose(s)); }, t, h);
  EXPECT_LT((composed.rotation - direct.rotation).norm(), 1e-14);
  EXPECT_LT((composed.origin_m - direct.origin_m).norm(), 1e-14);
  EXPECT_LT((composed.velocity_m_s - direct.velocity_m_s).norm(), 1e-6);
  EXPECT_LT((composed.angular_velocity_rad_s - direct.angular_velocity_rad_s).norm(), 1e-6);
  EXPECT_LT((composed.acceleration_m_s2 - direct.acceleration_m_s2).norm(), 1e-5);
  EXPECT_LT((composed.angular_acceleration_rad_s2 - direct.angular_acceleration_rad_s2).norm(), 1e-5);
  // And a material point's velocity is the derivative of its lab position.
  const Eigen::Vector3d x_child(0.1, -0.4, 0.25);
  const auto lab = [&](double s) { return Compose(ParentPose(s), ChildPose(s)).ToLab(x_child); };
  const Eigen::Vector3d v = (lab(t + h) - lab(t - h)) / (2 * h);
  const Eigen::Vector3d a = (lab(t + h) - 2 * lab(t) + lab(t - h)) / (h * h);
  EXPECT_LT((composed.PointVelocity(composed.ToLab(x_child)) - v).norm(), 1e-6);
  EXPECT_LT((composed.PointAcceleration(composed.ToLab(x_child)) - a).norm(), 1e-5);
}

TEST(MovingBodyTest, PitchRotationTurnsXTowardsZForNoseUp) {
  const Eigen::Vector3d x = PitchRotation(0.3) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.z(), std::sin(0.3), 1e-15);
  EXPECT_NEAR(x.x(), std::cos(0.3), 1e-15);
  EXPECT_NEAR(PitchRotation(0.3).determinant(), 1.0, 1e-15);
}

// The hierarchy must find the same nearest point as the brute-force search over every triangle
// (exactly: both evaluate the same closest-point routine on the winning triangle).
TEST(MovingBodyTest, BvhNearestPointEqualsTheBruteForceSearch) {
  const TriangleMesh sphere = Icosphere(Eigen::Vector3d(0.1, -0.2, 0.05), 0.5, 3);
  const TriangleBvh tree(sphere);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const NearestPoint q = tree.Nearest(x);
    const Eigen::Vector3d brute = ClosestPointOnSurfaces(x, {sphere});
    EXPECT_NEAR((q.point - x).norm(), (brute - x).norm(), 1e-14);
    EXPECT_NEAR(q.distance_m, (q.point - x).norm(), 1e-14);
  }
}



// A slab (solid for x < x_w) sliding along y at V and moving along x: beside a plane wall the
// reconstruction is exact for a linear profile. With v = V + S (x − x_w) in the fluid, every ghost
// takes V + S (x_GP − x_w), every deeper point V, and the points the wall uncovers when it moves
// from x_w to x_w − 0.1 (fresh points, first set to nonsense) take the profile too: the normal
// through a fresh point meets the wall and a point one cell out, where the profile is linear.
TEST(MovingBodyTest, MovingWallGhostSolidAndFreshValuesFollowALinearProfile) {
  const int n = 32;
  const Grid g = Box(n);
  const TriangleMesh slab = BoxMesh(Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(0, 2, 2));
  MovingGhostCells ib(g, {slab});
  const double V = 0.7, S = 2.0;
  auto place = [&](double x_w, FlowState* state) {
    RigidMotion m;
    m.origin_m = Eigen::Vector3d(x_w, 0, 0);
    m.velocity_m_s = Eigen::Vector3d(-0.3, V, 0);
    return ib.Place({m}, state);
  };
  place(0.3, nullptr);
  EXPECT_EQ(ib.ghost_count(1), n * (n + 1));  // one layer of v-points behind the wall
  FlowState state = MakeFlowState(g);
  const LocationGrid vg(g, 1);
  auto profile = [&](double x, double x_w) { return V + S * (x - x_w); };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < n; ++i) state.vel[1](i, j, k) = vg.coord[0][i] > 0.3 ? profile(vg.coord[0][i], 0.3) : 99.0;
  ib.ImposeVelocity(state.vel);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = vg.coord[0][i];
        if (x > 0.3) continue;
        const bool ghost = x > 0.3 - 2.0 / n;
        EXPECT_NEAR(state.vel[1](i, j, k), ghost ? profile(x, 0.3) : V, 1e-12) << i << " " << j << " " << k;
      }
  // Retreat by 0.1 (1.6 cells): the points in (0.2, 0.3] become fresh. The flow beyond them
  // already has the profile of the wall's new position.
  for (int k = 0; k < n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < n; ++i) state.vel[1](i, j, k) = vg.coord[0][i] > 0.3 ? profile(vg.coord[0][i], 0.2) : 99.0;
  const PlacementStats stats = place(0.2, &state);
  // Uncovered: one plane of u (x-faces at 0.25) and two of v and of w (centres at 0.219, 0.281).
  EXPECT_EQ(stats.fresh, 1L * n * n + 4L * n * (n + 1));
  int fresh_checked = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = vg.coord[0][i];
        if (x <= 0.2 || x > 0.3) continue;
        EXPECT_NEAR(state.vel[1](i, j, k), profile(x, 0.2), 1e-12) << i << " " << j << " " << k;
        ++fresh_checked;
      }
  EXPECT_EQ(fresh_checked, 2 * n * (n + 1));
}

}  // namespace
}  // namespace hoverlab::cfd
