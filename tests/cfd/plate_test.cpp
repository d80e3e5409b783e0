// Validation of thin moving plates, as the moth's wings are represented (moth_bodies.h): a
// rectangular plate of chord c, span b = 4c and thickness `wing_thickness_cells` fine cells (the
// moth's wing mesh, sim/model/moth_meshes.h, with a rectangular planform) translating at constant
// speed U and angle of attack α through fluid at rest in a closed box, at Re = U c/ν = 200. Its
// lift and drag coefficients, C = F / (½ ρ U² c b), averaged over the 2nd and 3rd chord of travel,
// are compared with the fits of Dickinson, Lehmann & Sane (1999, Science 284:1954) for a revolving
// wing at Re ≈ 100–250 (α in degrees),
//   C_L = 0.225 + 1.58 sin(2.13α − 7.20),   C_D = 1.92 − 1.55 cos(2.04α − 9.82),
// within the 15 % of issue 8 (REFERENCES.md: a revolving or translating plate is within ≈ 10–15 %
// of them after 2–3 chords of travel at Re ≈ 100–250).
//
// Two estimates of the loads: the surface integral of moving_surface_forces.h, and the closed
// box's control volume (momentum_balance.h): the fluid in a closed box gains momentum only from
// the plate and the walls, and its momentum stays −ρ V_plate U_plate (constant once the plate
// runs at U), so the force the discrete plate exerts is the walls' pressure force on the fluid.
//
// Measured at the moth's resolution (c/h = 8, two cells thick: t/c = 0.25; 2026-12-12, ≈ 5 min on
// one loaded core), means over chords 2–3, surface integral (control volume) [Dickinson]:
//   α = 20°: C_L 0.81 (1.20) [1.14], C_D 0.61 (0.61) [0.59];
//   α = 45°: C_L 1.17 (1.21) [1.81], C_D 1.52 (1.75) [1.70].
// With the surface integral at the triangle centroids only (before moving_surface_forces.h
// subdivided them): 20°: C_L 0.73; 45°: C_L 1.23, C_D 1.58; at 128 steps per chord 1.30 (1.28),
// C_D 1.64 (1.81), so the time step is converged to ≈ 6 %; at 32 or 48 steps per chord (the plate
// moving h/4 or h/6 per step) C_L 0.65 (0.56) and 0.68 (0.61), C_D 1.00 (1.04): half the force.
// The force oscillates at the rate the plate crosses grid lines (±35 % of the mean at 64 steps
// per chord, its peaks near Dickinson's values), and the mean of that oscillation falls with the
// step; the moth's hover lift does not (400, 600 and 800 steps per wingbeat agree to 4 %).
// So at this resolution the drag is right; the lift at 20° is right in the flow (control volume)
// while the surface integral misses 30 % of it (its probes sit 1.5 and 3 h out, where the
// pressure jump across the plate, smeared through the plate's interior by the projection, has
// partly decayed); the lift at 45° is a third short in the flow itself. This test asserts the
// issue's criterion and fails on those lifts until thin plates are resolved better.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sim/cfd/momentum_balance.h"
#include "sim/cfd/moving_body.h"
#include "sim/cfd/moving_surface_forces.h"
#include "sim/cfd/projection.h"
#include "sim/model/moth_meshes.h"

namespace hoverlab::cfd {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

double DickinsonLift(double alpha_deg) { return 0.225 + 1.58 * std::sin((2.13 * alpha_deg - 7.20) * kDeg); }
double DickinsonDrag(double alpha_deg) { return 1.92 - 1.55 * std::cos((2.04 * alpha_deg - 9.82) * kDeg); }

struct PlateSettings {
  double alpha_deg = 45;
  int cells_per_chord = 8;     // the moth at 64³: c̄ / h ≈ 8
  double thickness_cells = 2;  // the moth's wing_thickness_cells
  double reynolds = 200;
  double travel_chords = 3;
  double steps_per_chord = 64;  // the plate moves h/8 per step (CFL ≈ 0.3–0.35 measured)
};

struct PlateCoefficients {
  double lift = 0, drag = 0;              // surface integral
  double lift_walls = 0, drag_walls = 0;  // the walls' pressure (control volume)
};

// A fine uniform band around the path of the plate and geometric growth to walls 8 c away.
Axis PlateAxis(double fine_min, double fine_max, double h, double wall) {
  AxisSpec a{-wall, wall, 0, false, {}};
  a.stretching.type = Stretching::Type::kFocused;
  a.stretching.fine_min_m = fine_min;
  a.stretching.fine_max_m = fine_max;
  a.stretching.fine_cells = static_cast<int>(std::lround((fine_max - fine_min) / h));
  a.cells = a.stretching.fine_cells + 24;
  return Axis(a, "axis");
}

// The moth's wing mesh with a rectangular planform: span along y from the root, chord along x
// with the leading edge at +x̂₀ c, normal z.
TriangleMesh PlateMesh(double chord, double span, double thickness) {
  MothModel plate;
  plate.wing.length_m = span;
  plate.wing.mean_chord_m = chord;
  plate.wing.thickness_m = thickness;
  plate.wing.feathering_axis_chords = 0.5;
  plate.wing.planform.r_over_R = {0, 1};
  plate.wing.planform.chord_over_mean = {1, 1};
  return WingMesh(plate, 16);
}

// Averages over the window [2, 3] chords of travel; the plate starts at rest and reaches U after
// a quarter chord (a 1 − cos ramp), so the start is not an impulse.
PlateCoefficients RunTranslatingPlate(const PlateSettings& s) {
  const double c = 1, b = 4 * c, U = 1, rho = 1, nu = U * c / s.reynolds;
  const double h = c / s.cells_per_chord;
  Grid grid;
  // The plate's mid-chord travels from x = +1.5 c to −1.5 c.
  grid.axis[0] = PlateAxis(-2.25 * c, 2.25 * c, h, 8 * c);
  grid.axis[1] = PlateAxis(-0.5 * b - 0.75 * c, 0.5 * b + 0.75 * c, h, 8 * c);
  grid.axis[2] = PlateAxis(-1.0 * c, 1.0 * c, h, 8 * c);
  Boundaries bc;  // closed box at rest
  CfdOptions options;
  options.density_kg_m3 = rho;
  options.kinematic_viscosity_m2_s = nu;
  options.dt_s = c / (U * s.steps_per_chord);
  options.reference_velocity_m_s = U;
  options.divergence_tolerance = 1e-7;
  options.incremental_pressure = false;  // as moving bodies run (moth_flow.h: ForMovingBodies)
  options.Check(grid);
  FlowSolver solver(grid, bc, options);
  MovingGhostCells ib(grid, {PlateMesh(c, b, s.thickness_cells * grid.min_width())});
  solver.SetMovingBoundary(&ib);

  // Leading edge towards −x (the direction of travel), raised by α: the chord (part x) maps to
  // (−cos α, 0, sin α), the span (part y) stays y, the plate normal follows.
  const double alpha = s.alpha_deg * kDeg;
  Eigen::Matrix3d rotation;
  rotation.col(0) = Eigen::Vector3d(-std::cos(alpha), 0, std::sin(alpha));
  rotation.col(1) = Eigen::Vector3d::UnitY();
  rotation.col(2) = rotation.col(0).cross(rotation.col(1));
  const double ramp = 0.25 * c / U;
  auto motion = [&](double t) {
    // Speed U (1 − cos(π t/t_r))/2 for t < t_r, then U; x the distance travelled.
    RigidMotion m;
    m.rotation = rotation;
    double x = 0, v = U, a = 0;
    if (t < ramp) {
      x = U * (t / 2 - ramp / (2 * kPi) * std::sin(kPi * t / ramp));
      v = U * (1 - std::cos(kPi * t / ramp)) / 2;
      a = U * kPi / (2 * ramp) * std::sin(kPi * t / ramp);
    } else {
      x = U * (t - ramp / 2);
    }
    m.origin_m = Eigen::Vector3d(1.5 * c - x, -0.5 * b, 0);
    m.velocity_m_s = Eigen::Vector3d(-v, 0, 0);
    m.acceleration_m_s2 = Eigen::Vector3d(-a, 0, 0);
    return m;
  };
  ib.Place({motion(0)}, nullptr);
  solver.Project();
  const double q_area = 0.5 * rho * U * U * c * b;
  PlateCoefficients sum;
  int samples = 0;
  const int steps = static_cast<int>(std::lround((s.travel_chords + 0.5 * ramp * U / c) * s.steps_per_chord));
  for (int n = 0; n < steps; ++n) {
    const double t_next = (n + 1) * options.dt_s;
    ib.Place({motion(t_next)}, &solver.state());
    const StepStats st = solver.Step();
    EXPECT_TRUE(st.finite);
    const double travel = U * (t_next - ramp / 2) / c;
    if (travel < 2 || travel > 3) continue;
    const SurfaceForces f = ComputeMovingSurfaceForces(grid, solver.state(), ib.surfaces_in_lab(), ib.motions(), rho,
                                                       nu, Eigen::Vector3d::Zero())[0];
    const Eigen::Vector3d walls = WallPressureForceOnFluid(grid, bc, solver.state(), rho);
    // Travel along −x: drag along +x, lift along +z.
    sum.lift += f.force_N.z() / q_area;
    sum.drag += f.force_N.x() / q_area;
    sum.lift_walls += walls.z() / q_area;
    sum.drag_walls += walls.x() / q_area;
    ++samples;
  }
  sum.lift /= samples, sum.drag /= samples, sum.lift_walls /= samples, sum.drag_walls /= samples;
  std::printf(
      "plate alpha %.0f deg, c/h %d, %.1f cells thick, Re %.0f: C_L %.3f (walls %.3f), C_D %.3f (walls %.3f); "
      "Dickinson 1999: C_L %.3f, C_D %.3f\n",
      s.alpha_deg, s.cells_per_chord, s.thickness_cells, s.reynolds, sum.lift, sum.lift_walls, sum.drag, sum.drag_walls,
      DickinsonLift(s.alpha_deg), DickinsonDrag(s.alpha_deg));
  return sum;
}

TEST(PlateTest, TranslatingPlateAtTheMothResolutionMatchesDickinson1999) {
  for (double alpha : {20.0, 45.0}) {
    PlateSettings s;
    s.alpha_deg = alpha;
    const PlateCoefficients m = RunTranslatingPlate(s);
    const double lift = DickinsonLift(alpha), drag = DickinsonDrag(alpha);
    EXPECT_NEAR(m.lift / lift, 1.0, 0.15) << "surface integral, alpha " << alpha;
    EXPECT_NEAR(m.drag / drag, 1.0, 0.15) << "surface integral, alpha " << alpha;
    EXPECT_NEAR(m.lift_walls / lift, 1.0, 0.15) << "control volume, alpha " << alpha;
    EXPECT_NEAR(m.drag_walls / drag, 1.0, 0.15) << "control volume, alpha " << alpha;
  }
}

}  // namespace
}  // namespace hoverlab::cfd
