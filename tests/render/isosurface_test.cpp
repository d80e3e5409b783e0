#include "sim/render/isosurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab {
namespace {

RectilinearScalar Grid(int n, double half) {
  RectilinearScalar f;
  for (int i = 0; i < n; ++i) {
    const double c = -half + 2 * half * i / (n - 1);
    f.x.push_back(c);
    f.y.push_back(c);
    f.z.push_back(c);
  }
  f.values.resize(static_cast<std::size_t>(n) * n * n);
  return f;
}

double SphereVolume(int n) {
  RectilinearScalar f = Grid(n, 1.5);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) f.values[(k * n + j) * n + i] = 1 - std::hypot(f.x[i], f.y[j], f.z[k]);  // > 0 inside
  const TriangleMesh mesh = Isosurface(f, 0.0);
  return ComputeSolidProperties(mesh).volume_m3;
}

TEST(IsosurfaceTest, SphereVolumeConvergesAtSecondOrder) {
  const double exact = 4.0 / 3.0 * std::numbers::pi;
  const double e1 = std::abs(SphereVolume(13) - exact), e2 = std::abs(SphereVolume(25) - exact);
  EXPECT_LT(e2, 0.01 * exact);
  EXPECT_GT(e1 / e2, 3.0);  // linear interpolation on edges: ~4× per halving of the spacing
}

TEST(IsosurfaceTest, QOfARigidRotationIsOmegaSquared) {
  // u = (−ω y, ω x, 0): pure rotation, Q = ω² everywhere, |curl u| = 2ω.
  const double omega = 3.0;
  RectilinearScalar u = Grid(6, 1), v = Grid(6, 1), w = Grid(6, 1);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const std::size_t at = (k * 6 + j) * 6 + i;
        u.values[at] = -omega * u.y[j];
        v.values[at] = omega * u.x[i];
        w.values[at] = 0;
      }
  for (double q : QCriterion(u, v, w).values) EXPECT_NEAR(q, omega * omega, 1e-9);
  for (double m : VorticityMagnitude(u, v, w).values) EXPECT_NEAR(m, 2 * omega, 1e-9);
  // Pure strain u = (x, −y, 0): Q = −1.
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const std::size_t at = (k * 6 + j) * 6 + i;
        u.values[at] = u.x[i];
        v.values[at] = -u.y[j];
      }
  for (double q : QCriterion(u, v, w).values) EXPECT_NEAR(q, -1.0, 1e-9);
}

}  // namespace
}  // namespace hoverlab
