// Surface integration of pressure and shear (sim/cfd/surface_forces.h) on an exact field: Stokes
// flow past a sphere, sampled onto the staggered grid. Its drag 6πμaU is a third pressure (2πμaU)
// and two thirds shear (4πμaU); each part must come out as the probes' extrapolations predict
// for this field. No flow solver is involved: this checks the probes, the wall formulas and the
// quadrature alone.
#include "sim/cfd/surface_forces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/cfd/body_meshes.h"
#include "sim/cfd/location_grid.h"

namespace hoverlab::cfd {
namespace {

// Stokes' solution for a sphere of radius A at rest at the origin in a stream U along x
// (Batchelor 1967 §4.9): velocity and kinematic pressure p/ρ.
Eigen::Vector3d StokesVelocity(const Eigen::Vector3d& x, double a) {
  const double r = x.norm(), ux = x.x();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX() * (1 - 0.75 * a / r - 0.25 * a * a * a / (r * r * r));
  u -= x * ux * (0.75 * a / (r * r * r) - 0.75 * a * a * a / std::pow(r, 5));
  return u;
}
double StokesPressure(const Eigen::Vector3d& x, double a, double nu) { return -1.5 * nu * a * x.x() / std::pow(x.norm(), 3); }

// The probes' constant-time search must give what the binary search gives, for every x: on the
// points, between them, a rounding away from them, outside and NaN, on a strongly stretched axis.
TEST(AxisLocatorTest, AgreesWithTheBinarySearchEverywhere) {
  std::vector<double> c = {-1.0};
  for (int i = 1; i < 40; ++i) c.push_back(c.back() + 1e-3 * std::pow(1.3, std::abs(i - 20)));
  const AxisLocator locator(c);
  auto expected = [&](double x) { return static_cast<int>(std::upper_bound(c.begin(), c.end(), x) - c.begin()) - 1; };
  std::vector<double> xs = {std::nan(""), -1e9, 1e9, c.front() - 1e-12, c.back() + 1e-12};
  for (const double p : c)
    for (const double x : {p, std::nextafter(p, -1e9), std::nextafter(p, 1e9)}) xs.push_back(x);
  for (int s = 0; s <= 10000; ++s) xs.push_back(c.front() - 0.01 + (c.back() - c.front() + 0.02) * s / 10000);
  for (const double x : xs) EXPECT_EQ(locator.LastAtOrBelow(x), expected(x)) << "x = " << x;
}

TEST(SurfaceForcesTest, StokesFlowGivesStokesDragAndItsPressureShare) {
  const double a = 0.5, nu = 1.0;
  Grid g;
  for (int d = 0; d < 3; ++d) g.axis[d] = Axis(AxisSpec{-1.2, 1.2, 48, false, {}}, "axis");  // h = a/10
  FlowState s = MakeFlowState(g);
  for (int c = 0; c < 3; ++c) {
    const LocationGrid lg(g, c);
    for (int k = 0; k < lg.n(2); ++k)
      for (int j = 0; j < lg.n(1); ++j)
        for (int i = 0; i < lg.n(0); ++i) s.vel[c](i, j, k) = StokesVelocity(lg.Point(i, j, k), a)[c];
  }
  const LocationGrid centres(g, 3);
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i) s.phi(i, j, k) = StokesPressure(centres.Point(i, j, k), a, nu);
  const SurfaceForces f = ComputeSurfaceForces(g, s, {Icosphere(Eigen::Vector3d::Zero(), a, 4)}, 1.0, nu,
                                               Eigen::Vector3d::Zero());
  const double stokes = 6 * std::numbers::pi * nu * a;
  // What the probes must give on this exact field. Pressure: p ∝ (a/r)² along the normal, and the
  // wall value is extrapolated with ∂p/∂n = 0, which Stokes flow does not have, so the pressure
  // drag is the exact 2πμaU times (d₂² q(d₁) − d₁² q(d₂))/(d₂² − d₁²), q(d) = (a/(a+d))² (0.81).
  // Shear: u_t ∝ f(r) = 1 − 3a/(4r) − a³/(4r³) with f′(a) = 3/(2a); the cubic through the probes
  // gives (18 f₁ − 9 f₂ + 2 f₃)/(9h) instead (0.978 of it).
  const double h = 2.4 / 48, d[3] = {1.5 * h, 3 * h, 4.5 * h};
  auto q = [&](double x) { return std::pow(a / (a + x), 2); };
  auto fr = [&](double x) { const double r = a + x; return 1 - 0.75 * a / r - 0.25 * std::pow(a / r, 3); };
  const double pressure_factor = (d[1] * d[1] * q(d[0]) - d[0] * d[0] * q(d[1])) / (d[1] * d[1] - d[0] * d[0]);
  const double shear_factor = (18 * fr(d[0]) - 9 * fr(d[1]) + 2 * fr(d[2])) / (9 * h) / (1.5 / a);
  const double pressure = f.pressure_force_N.x(), viscous = f.force_N.x() - pressure;
  std::printf("Stokes sphere: pressure %.4f of 2πμaU (probes predict %.4f), viscous %.4f of 4πμaU (%.4f)\n",
              pressure / (stokes / 3), pressure_factor, viscous / (2 * stokes / 3), shear_factor);
  // Left over: the inscribed icosphere (its area 0.4 % short) and the O(h²) trilinear
  // interpolation at the probes, amplified by the one-sided slope (measured 1.9 % on the shear):
  // 1 % on the pressure part, 3 % on the shear part.
  EXPECT_NEAR(pressure / (pressure_factor * stokes / 3), 1.0, 0.01);
  EXPECT_NEAR(viscous / (shear_factor * 2 * stokes / 3), 1.0, 0.03);
  EXPECT_LT(std::abs(f.force_N.y()) + std::abs(f.force_N.z()), 1e-3 * stokes);  // symmetric
  EXPECT_LT(f.moment_Nm.norm(), 1e-3 * stokes * a);
}

}  // namespace
}  // namespace hoverlab::cfd
