// The explicit rigid-body coupling: the free body's integrator, the moth's two-body dynamics
// with CFD loads, and the moth's parts placed by the flight state.
#include "sim/cfd/rigid_body_coupling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/cfd/body_meshes.h"
#include "tests/cfd/box_shapes.h"
#include "sim/cfd/moth_bodies.h"
#include "sim/cfd/moth_flow.h"
#include "sim/cfd/moving_body.h"
#include "sim/cfd/moving_surface_forces.h"
#include "sim/cfd/projection.h"
#include "sim/model/mass_properties.h"

namespace hoverlab::cfd {
namespace {

const std::string kModel = std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json";

// The controller of TYPE, with Case 1's gains where it has gains.
ControllerSettings Case1Controller(ControllerType type) {
  ControllerSettings settings;
  settings.type = type;
  settings.G_C_star = 0.2;
  settings.G_V_star = 0.1;
  settings.t_C_star = 0.1;
  settings.t_V_star = 1;
  return settings;
}

// Under a constant load the motion is a parabola; the integrator holds the load over the step
// and so must reproduce it to rounding after any number of steps.
TEST(RigidBodyCouplingTest, FreeBodyFollowsTheParabolaOfAConstantLoad) {
  FreeBody3Dof b;
  b.mass_kg = 2;
  b.pitch_inertia_kg_m2 = 0.5;
  b.gravity_m_s2 = Eigen::Vector2d(0, -9.81);
  b.velocity_m_s = Eigen::Vector2d(1, 2);
  const Eigen::Vector2d force(4, 6);
  for (int n = 0; n < 100; ++n) b.Step(force, 0.25, 0.01);
  const double t = 1.0;
  const Eigen::Vector2d a = force / 2 + Eigen::Vector2d(0, -9.81);
  EXPECT_LT((b.position_m - (Eigen::Vector2d(1, 2) * t + 0.5 * a * t * t)).norm(), 1e-12);
  EXPECT_LT((b.velocity_m_s - (Eigen::Vector2d(1, 2) + a * t)).norm(), 1e-12);
  EXPECT_NEAR(b.pitch_rad, 0.5 * 0.5 * t * t, 1e-12);
}

// Loads that equal the trim of MODEL.md (F = (0, m g) in the lab, M_w = M*) hold the hover
// posture at rest for every controller: the CFD coupling uses the same equations as the reduced
// model, whose reference state is an equilibrium to machine precision.
TEST(RigidBodyCouplingTest, TrimLoadsHoldTheHoverPostureForEveryController) {
  const MothModel moth = LoadMothModel(kModel);
  const MassProperties mass = ComputeMassProperties(moth);
  const ReducedModel model = MakeCfdFlightModel(moth, mass);
  ReducedModel reference = model;
  SetEquilibriumTrim(&reference);
  HingeLoads trim;
  trim.force_in_lab_N = Eigen::Vector2d(0, model.total_mass_kg() * model.gravity_m_s2);
  trim.wing_moment_Nm = reference.trim_moment_Nm;
  for (ControllerType type : {ControllerType::kOpenLoop, ControllerType::kIdealised, ControllerType::kNeurosensory}) {
    const ControllerSettings settings = Case1Controller(type);
    CoupledMothFlight flight(model, settings, 0.0, Eigen::Vector2d(0.01, -0.02), 1e-4);
    for (int n = 0; n < 400; ++n) flight.Step(trim);
    const FlightState<double>& y = flight.state();
    EXPECT_NEAR(y[kHingeX], 0.01, 1e-12) << ControllerTypeName(type);
    EXPECT_NEAR(y[kHingeZ], -0.02, 1e-12);
    EXPECT_NEAR(y[kBodyPitch], moth.body_pitch_rad, 1e-12);
    EXPECT_NEAR(y[kStrokePlane], moth.stroke_plane_rad, 1e-12);
    EXPECT_NEAR(flight.ControlTorque(flight.Evaluate(trim), trim), 0.0, 1e-15);
  }
}

// A nose-up moment on the body alone pitches the body up (and, with the wings free at zero
// gain, the stroke plane less or the other way); the free-hinge result must equal the two-body
// equations with M_b in the θ_b row, written out here from MODEL.md's 2×2 system.
TEST(RigidBodyCouplingTest, BodyMomentActsInTheBodyRow) {
  const MothModel moth = LoadMothModel(kModel);
  const ReducedModel model = MakeCfdFlightModel(moth, ComputeMassProperties(moth));
  ReducedModel reference = model;
  SetEquilibriumTrim(&reference);
  ControllerSettings free;
  free.type = ControllerType::kNeurosensory;  // zero gains: T_h = T_wb*
  CoupledMothFlight flight(model, free, 0.0, Eigen::Vector2d::Zero(), 1e-4);
  HingeLoads loads;
  loads.force_in_lab_N = Eigen::Vector2d(0, model.total_mass_kg() * model.gravity_m_s2);
  loads.wing_moment_Nm = reference.trim_moment_Nm;
  loads.body_moment_Nm = 1e-5;
  const FlightDynamics<double> d = flight.Evaluate(loads);
  // At the trim posture every other term cancels: A [θ̈_b; θ̈_w] = [M_b; 0].
  const double m_b = model.body_mass_kg, m_w = model.wing_mass_kg, m = m_b + m_w;
  const Eigen::Vector2d d_b = model.body_com_in_body_m, d_w = model.wing_com_in_stroke_plane_m;
  auto e = [](double th, const Eigen::Vector2d& v) {
    return Eigen::Vector2d(-(std::sin(th) * v.x() + std::cos(th) * v.y()), std::cos(th) * v.x() - std::sin(th) * v.y());
  };
  const Eigen::Vector2d e_b = e(moth.body_pitch_rad, d_b), e_w = e(moth.stroke_plane_rad, d_w);
  const double A11 = model.body_inertia_kg_m2 + m_b * d_b.squaredNorm() - m_b * m_b * d_b.squaredNorm() / m;
  const double A22 = model.wing_inertia_kg_m2 + m_w * d_w.squaredNorm() - m_w * m_w * d_w.squaredNorm() / m;
  const double A12 = -(m_b * m_w / m) * e_b.dot(e_w);
  const double det = A11 * A22 - A12 * A12;
  EXPECT_NEAR(d.derivative[kBodyPitchRate], A22 * 1e-5 / det, 1e-9 * std::abs(A22 * 1e-5 / det));
  EXPECT_NEAR(d.derivative[kStrokePlaneRate], -A12 * 1e-5 / det, 1e-9 * std::abs(A22 * 1e-5 / det));
  EXPECT_GT(d.derivative[kBodyPitchRate], 0);
  EXPECT_NEAR(flight.TrueHingeTorque(d, loads), reference.trim_hinge_torque_Nm, 1e-15);
}

// The parts follow the flight state: the body's nose and the wing roots where the pitch
// rotation about the hinge puts them, the right wing the mirror image of the left, and the wing
// velocity the derivative of its placement (the stroke plane pitching adds ω × r).
TEST(RigidBodyCouplingTest, MothPartsArePlacedAndMovedByTheFlightState) {
  const MothModel moth = LoadMothModel(kModel);
  MothPlacement p;
  p.hinge_m = Eigen::Vector3d(0.01, 0, -0.005);
  p.hinge_velocity_m_s = Eigen::Vector2d(0.1, -0.2);
  p.body_pitch_rad = 0.6;
  p.stroke_plane_rad = 0.35;
  p.stroke_plane_rate_rad_s = 2.0;
  const double t = 0.013;
  const std::vector<RigidMotion> m = MothPartMotions(moth, p, t);
  ASSERT_EQ(m.size(), 3u);
  const Eigen::Vector3d nose_in_body(0.015, 0, -0.002);
  const Eigen::Vector3d nose = m[kMothBody].ToLab(nose_in_body);
  EXPECT_LT((nose - (p.hinge_m + Eigen::Vector3d(0.015 * std::cos(0.6) + 0.002 * std::sin(0.6), 0,
                                                 0.015 * std::sin(0.6) - 0.002 * std::cos(0.6))))
                .norm(),
            1e-15);
  const Eigen::Vector3d x_wing(0.003, 0.03, 0.0005);  // a point of the left wing, wing frame
  const Eigen::Vector3d mirrored(0.003, -0.03, 0.0005);
  const Eigen::Vector3d left = m[kMothLeftWing].ToLab(x_wing), right = m[kMothRightWing].ToLab(mirrored);
  EXPECT_NEAR(left.y(), -right.y(), 1e-15);  // hinge at y = 0: mirror images
  EXPECT_NEAR(left.x(), right.x(), 1e-15);
  EXPECT_NEAR(left.z(), right.z(), 1e-15);
  // Velocity against a difference quotient of the placement with the stroke plane turning.
  const double h = 1e-6;
  auto at = [&](double s) {
    MothPlacement q = p;
    q.hinge_m += (s - t) * Eigen::Vector3d(p.hinge_velocity_m_s.x(), 0, p.hinge_velocity_m_s.y());
    q.stroke_plane_rad += (s - t) * p.stroke_plane_rate_rad_s;
    return MothPartMotions(moth, q, s)[kMothLeftWing].ToLab(x_wing);
  };
  const Eigen::Vector3d v = (at(t + h) - at(t - h)) / (2 * h);
  EXPECT_LT((m[kMothLeftWing].PointVelocity(left) - v).norm(), 1e-5 * v.norm());
}


// The 6DoF placement of a symmetric state moves every part exactly as the longitudinal placement
// of the same state does (LongitudinalMothPlacement, MothFlow's for dof 3): the frames by quaternion and
// composition against PitchedFrameMotion, so round-off.
TEST(RigidBodyCouplingTest, SixDofPlacementOfASymmetricStateIsTheLongitudinalOne) {
  const MothModel moth = LoadMothModel(kModel);
  FlightState<double> y, dy;
  y << 0.01, -0.005, 0.6, 0.35, 0.1, -0.2, 1.5, 2.0;
  dy << 0.1, -0.2, 1.5, 2.0, 3.0, -1.0, 40.0, -25.0;
  const MothPlacement planar = LongitudinalMothPlacement(y, dy, 0.0);
  SixDofState d6 = SixDofState::Zero();
  d6.segment<3>(kSixHingeVelocity) = Eigen::Vector3d(dy[kHingeXRate], 0, dy[kHingeZRate]);
  d6[kSixAngularVelocity + 1] = -dy[kBodyPitchRate];
  d6[kSixHingeAngleRate] = dy[kStrokePlaneRate] - dy[kBodyPitchRate];
  const MothPlacement six = SixDofMothPlacement(SixDofStateFromPlanar(y), d6);
  EXPECT_NEAR(six.body_pitch_rad, planar.body_pitch_rad, 1e-15);
  EXPECT_NEAR(six.stroke_plane_rad, planar.stroke_plane_rad, 1e-15);
  EXPECT_NEAR(six.stroke_plane_rate_rad_s, planar.stroke_plane_rate_rad_s, 1e-14);
  const double t = 0.013;
  const std::vector<RigidMotion> a = MothPartMotions(moth, planar, t), b = MothPartMotions(moth, six, t);
  for (int part = 0; part < 3; ++part) {
    EXPECT_LT((a[part].rotation - b[part].rotation).norm(), 1e-15) << part;
    EXPECT_LT((a[part].origin_m - b[part].origin_m).norm(), 1e-17) << part;
    EXPECT_LT((a[part].velocity_m_s - b[part].velocity_m_s).norm(), 1e-13 * a[part].velocity_m_s.norm()) << part;
    EXPECT_LT((a[part].angular_velocity_rad_s - b[part].angular_velocity_rad_s).norm(),
              1e-13 * a[part].angular_velocity_rad_s.norm()) << part;
    EXPECT_LT((a[part].acceleration_m_s2 - b[part].acceleration_m_s2).norm(), 1e-13 * a[part].acceleration_m_s2.norm())
        << part;
    EXPECT_LT((a[part].angular_acceleration_rad_s2 - b[part].angular_acceleration_rad_s2).norm(),
              1e-13 * a[part].angular_acceleration_rad_s2.norm()) << part;
  }
}

// An asymmetric body with its principal axes turned away from the body frame (so the full tensor
// is used), spinning free of torque: the angular momentum in the lab and the kinetic energy are
// conserved to the integrator's order. RK4 is fourth order: halving dt cuts the error by ≈ 16.
TEST(RigidBodyCouplingTest, TorqueFreeAsymmetricBodyConservesMomentumAndEnergyToFourthOrder) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d I = turn * Eigen::Vector3d(1, 2, 3).asDiagonal() * turn.transpose();
  double error_L[2], error_E[2];
  for (int level = 0; level < 2; ++level) {
    FreeBody6Dof b;
    b.inertia_in_body_kg_m2 = I;
    b.angular_velocity_in_body_rad_s = Eigen::Vector3d(0.3, 1.0, -0.5);
    const Eigen::Vector3d L0 = b.AngularMomentumInLab();
    const double E0 = b.RotationalEnergy();
    const double dt = 0.02 / (1 << level);
    error_L[level] = error_E[level] = 0;
    for (int n = 0; n < (500 << level); ++n) {  // 10 s, a few tumbles
      b.Step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);
      error_L[level] = std::max(error_L[level], (b.AngularMomentumInLab() - L0).norm() / L0.norm());
      error_E[level] = std::max(error_E[level], std::abs(b.RotationalEnergy() - E0) / E0);
    }
    EXPECT_NEAR(b.lab_from_body.norm(), 1.0, 1e-15);
  }
  std::printf("largest relative error over 10 s: |L| %.3g, %.3g (ratio %.1f); E %.3g, %.3g (ratio %.1f)\n", error_L[0],
              error_L[1], error_L[0] / error_L[1], error_E[0], error_E[1], error_E[0] / error_E[1]);
  EXPECT_LT(error_L[0], 1e-5);
  EXPECT_LT(error_E[0], 1e-5);
  EXPECT_GT(error_L[0] / error_L[1], 12.0);
  EXPECT_GT(error_E[0] / error_E[1], 12.0);
}

// Spin about the intermediate axis of I = diag(1, 2, 3) is unstable: linearising Euler's
// equations about ω = (0, Ω, 0), ω̈₁ = Ω² (I₂ − I₁)(I₃ − I₂)/(I₁ I₃) ω₁, so a small ω₁ = ε grows as
// ε cosh(λ t), λ = Ω/√3. Spin about the other two axes stays near where it started.
TEST(RigidBodyCouplingTest, IntermediateAxisSpinIsUnstable) {
  const double eps = 1e-7, dt = 1e-3, lambda = 1 / std::sqrt(3.0);
  FreeBody6Dof b;
  b.inertia_in_body_kg_m2 = Eigen::Vector3d(1, 2, 3).asDiagonal();
  b.angular_velocity_in_body_rad_s = Eigen::Vector3d(eps, 1, 0);
  for (int n = 0; n < 10000; ++n) b.Step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);  // t = 10 s
  const double grown = b.angular_velocity_in_body_rad_s.x() / eps;
  std::printf("intermediate axis: perturbation grew %.1f-fold in 10 s, linear theory cosh(10/sqrt 3) = %.1f\n", grown,
              std::cosh(10 * lambda));
  EXPECT_NEAR(grown / std::cosh(10 * lambda), 1.0, 1e-3);  // still linear: ε e^{λt} ≈ 1e-5
  double flipped = 0;
  for (int n = 0; n < 30000; ++n) {
    b.Step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);
    flipped = std::max(flipped, std::abs(b.angular_velocity_in_body_rad_s.x()));
  }
  EXPECT_GT(flipped, 0.1);  // it flips over: O(1), not O(ε)
  for (int axis : {0, 2}) {
    FreeBody6Dof s;
    s.inertia_in_body_kg_m2 = Eigen::Vector3d(1, 2, 3).asDiagonal();
    s.angular_velocity_in_body_rad_s = Eigen::Vector3d::Unit(axis) + eps * Eigen::Vector3d::Unit(1);
    double largest = 0;
    for (int n = 0; n < 20000; ++n) {
      s.Step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);
      largest = std::max(largest, std::abs(s.angular_velocity_in_body_rad_s.y()));
    }
    EXPECT_LT(largest, 3 * eps) << axis;  // bounded oscillation: amplitude of order ε
  }
}

// From rest, a constant moment M about a principal axis turns the body about that axis by
// θ = M t²/(2 I) (ω = M t / I is linear in t, which RK4 integrates exactly; the quaternion's
// angle, quadratic, to O(dt⁴)); a constant force gives the translation's parabola exactly.
TEST(RigidBodyCouplingTest, ConstantMomentFromRestTurnsAsTheSquareOfTime) {
  FreeBody6Dof b;
  b.mass_kg = 2;
  b.inertia_in_body_kg_m2 = Eigen::Vector3d(1, 2, 3).asDiagonal();
  b.gravity_m_s2 = Eigen::Vector3d(0, 0, -9.81);
  const Eigen::Vector3d force(1, -2, 3), moment(0, 0.5, 0);
  const double dt = 1e-3;
  for (int n = 0; n < 2000; ++n) b.Step(force, moment, dt);
  const double t = 2, theta = 0.5 * t * t / (2 * 2);
  const Eigen::AngleAxisd turned(b.lab_from_body);
  EXPECT_NEAR(turned.angle() * turned.axis().y(), theta, 1e-12);
  EXPECT_NEAR(std::abs(turned.axis().y()), 1.0, 1e-15);
  EXPECT_NEAR(b.angular_velocity_in_body_rad_s.y(), 0.5 * t / 2, 1e-12);
  const Eigen::Vector3d a = force / 2 + b.gravity_m_s2;
  EXPECT_LT((b.position_m - 0.5 * a * t * t).norm(), 1e-12);
  // The placement's motion: lab angular velocity and acceleration about y.
  const RigidMotion m = b.Motion();
  EXPECT_NEAR(m.angular_velocity_rad_s.y(), 0.5 * t / 2, 1e-12);
  EXPECT_NEAR(m.angular_acceleration_rad_s2.y(), 0.25, 1e-12);
}

// The 6DoF moth flown through the same sequence of symmetric loads as the 3DoF CoupledMothFlight
// (trim loads with a wingbeat-period oscillation of force and both moments, as the CFD gives
// them), for every controller: the longitudinal state is the same and nothing leaves the plane.
// Both solve the same equations by double-precision RK4 from the same start; they differ in
// the arithmetic (a 7×7 solve in 6DoF, a 2×2 elimination in 3DoF), so they agree to round-off
// grown by the dynamics over 2000 steps (open loop is unstable): 1e-9 relative, measured ≈ 1e-12.
TEST(RigidBodyCouplingTest, SixDofMothInSymmetricFlightIsTheThreeDofMoth) {
  const MothModel moth = LoadMothModel(kModel);
  const MassProperties mass = ComputeMassProperties(moth);
  const ReducedModel model = MakeCfdFlightModel(moth, mass);
  const SixDofMothModel six_model = MakeSixDofMothModel(model, mass);
  ReducedModel reference = model;
  SetEquilibriumTrim(&reference);
  const double weight = model.total_mass_kg() * model.gravity_m_s2, dt = 1e-4;
  for (ControllerType type : {ControllerType::kOpenLoop, ControllerType::kIdealised, ControllerType::kNeurosensory}) {
    const ControllerSettings settings = Case1Controller(type);
    const double tilt = 10 * std::numbers::pi / 180;
    CoupledMothFlight three(model, settings, tilt, Eigen::Vector2d(0.01, -0.02), dt);
    CoupledMothFlight6Dof six(six_model, settings, tilt, Eigen::Vector3d(0.01, 0, -0.02), dt);
    double worst = 0, worst_torque = 0, lateral = 0;
    for (int n = 0; n < 2000; ++n) {
      const double phase = 2 * std::numbers::pi * n * dt / model.period_s;
      HingeLoads loads;
      loads.force_in_lab_N = Eigen::Vector2d(0.3 * weight * std::sin(phase), weight * (1 + 0.8 * std::cos(2 * phase)));
      loads.wing_moment_Nm = reference.trim_moment_Nm + 2e-5 * std::sin(2 * phase + 0.3);
      loads.body_moment_Nm = 1e-6 * std::cos(phase);
      SixDofLoads loads6;
      loads6.force_in_lab_N = Eigen::Vector3d(loads.force_in_lab_N.x(), 0, loads.force_in_lab_N.y());
      loads6.wing_moment_in_lab_Nm = Eigen::Vector3d(0, -loads.wing_moment_Nm, 0);
      loads6.body_moment_in_lab_Nm = Eigen::Vector3d(0, -loads.body_moment_Nm, 0);
      const double torque3 = three.ControlTorque(three.Evaluate(loads), loads);
      const double torque6 = six.ControlTorque(six.Evaluate(loads6));
      worst_torque = std::max(worst_torque, std::abs(torque6 - torque3) / (std::abs(torque3) + 1e-7));
      three.Step(loads);
      six.Step(loads6);
      const FlightState<double>& y = three.state();
      const SixDofState& z = six.state();
      const BodyAttitude body = BodyAttitudeOf(AttitudeOf(z).toRotationMatrix());
      const StrokePlanePitch beta = StrokePlanePitchOf(z);
      const double position = std::abs(y[kHingeX]) + std::abs(y[kHingeZ]) + 1e-3;
      const double speed = std::abs(y[kHingeXRate]) + std::abs(y[kHingeZRate]) + 1e-3;
      const double rate = std::abs(y[kBodyPitchRate]) + std::abs(y[kStrokePlaneRate]) + 1e-2;
      worst = std::max({worst, (std::abs(z[kSixHinge] - y[kHingeX]) + std::abs(z[kSixHinge + 2] - y[kHingeZ])) / position,
                        (std::abs(z[kSixHingeVelocity] - y[kHingeXRate]) +
                         std::abs(z[kSixHingeVelocity + 2] - y[kHingeZRate])) / speed,
                        std::abs(body.pitch_rad - y[kBodyPitch]) + std::abs(beta.angle_rad - y[kStrokePlane]),
                        (std::abs(-z[kSixAngularVelocity + 1] - y[kBodyPitchRate]) +
                         std::abs(beta.rate_rad_s - y[kStrokePlaneRate])) / rate});
      lateral = std::max({lateral, std::abs(z[kSixHinge + 1]), std::abs(z[kSixHingeVelocity + 1]),
                          std::abs(z[kSixAngularVelocity]), std::abs(z[kSixAngularVelocity + 2]), std::abs(body.roll_rad),
                          std::abs(body.yaw_rad)});
    }
    const FlightState<double>& y = three.state();
    std::printf("%s: after 2000 steps theta_b %.3f deg, beta %.3f deg; largest relative difference %.2g, control "
                "torque %.2g; lateral %.2g\n",
                ControllerTypeName(type).c_str(), y[kBodyPitch] * 180 / std::numbers::pi,
                y[kStrokePlane] * 180 / std::numbers::pi, worst, worst_torque, lateral);
    EXPECT_LT(worst, 1e-9) << ControllerTypeName(type);
    EXPECT_LT(worst_torque, 1e-9) << ControllerTypeName(type);
    EXPECT_EQ(lateral, 0.0) << ControllerTypeName(type);  // exact zeros: nothing couples out of the plane
  }
}


// The coupled sphere of coupled_sphere_test.cpp, smaller (24³, R/h = 4, 30 steps), launched
// obliquely in the x–z plane and spinning about y so that every longitudinal load acts (drag,
// and the viscous torque that slows the spin), run with FreeBody3Dof and with FreeBody6Dof.
// - Fed the in-plane loads (F_x, F_z, M_y), the 6DoF body must repeat the 3DoF run: the
//   translation is the same arithmetic and the rotation differs only by RK4 on the quaternion
//   against the exact pitch parabola (O(dt⁵) per step, ≈ 1e-11 rad here), so the bodies are
//   placed within ≈ 1e-11 R of each other and the flows agree to that level: 1e-8 relative.
// - Fed all the loads, it also moves sideways: the grid and the icosphere are mirror-symmetric
//   in y and the loads are at t = 0 (F_y/|F| ≈ 1e-16), but from the first flow step on the flow
//   solver breaks the mirror symmetry at ≈ 1e-4 of the force (measured; the likely source is the
//   fresh-point fill of moving_body.cpp, whose fixed-point sweeps run in lexicographic order), so
//   the lateral state reaches ≈ 4e-6 of the launch speed (bounded here at 1e-4); in-plane the
//   run still agrees with the 3DoF one to ≈ 1e-9 (the sideways offset, ≈ 1e-6 R, moves the
//   in-plane loads only at second order, by mirror symmetry): 1e-8.
TEST(RigidBodyCouplingTest, SixDofSphereInTheFlowRepeatsTheThreeDofRun) {
  const double R = 1, rho = 1, nu = 0.1, dt = 0.02, spin = 1.0;
  const Eigen::Vector2d launch(0.8, 0.6);  // (x, z), m/s
  const Grid grid = PeriodicCube(3 * R, 24);
  const Boundaries bc = PeriodicBoundaries();
  CfdOptions options;
  options.density_kg_m3 = rho;
  options.kinematic_viscosity_m2_s = nu;
  options.dt_s = dt;
  options.reference_velocity_m_s = 1;
  options.divergence_tolerance = 1e-10;
  options = ForMovingBodies(options);
  options.Check(grid);
  const double mass = 4 * rho * 4.0 / 3 * std::numbers::pi * R * R * R, inertia = 0.4 * mass * R * R;
  struct Sample {
    Eigen::Vector3d position, velocity;
    double pitch, pitch_rate, lateral;
  };
  // Runs 30 coupled steps; MOVE advances the body under (force, moment about its centre) and
  // returns its motion and state.
  auto run = [&](auto&& move) {
    FlowSolver solver(grid, bc, options);
    MovingGhostCells ib(grid, {Icosphere(Eigen::Vector3d::Zero(), R, 3)});
    solver.SetMovingBoundary(&ib);
    std::vector<Sample> samples;
    Sample sample{};
    ib.Place({move(nullptr, &sample)}, nullptr);
    solver.Project();
    for (int step = 0; step < 30; ++step) {
      const SurfaceForces f = ComputeMovingSurfaceForces(grid, solver.state(), ib.surfaces_in_lab(), ib.motions(), rho,
                                                         nu, ib.motions()[0].origin_m)[0];
      const RigidMotion m = move(&f, &sample);
      ib.Place({m}, &solver.state());
      EXPECT_TRUE(solver.Step().finite);
      samples.push_back(sample);
    }
    return samples;
  };
  FreeBody3Dof three;
  three.mass_kg = mass;
  three.pitch_inertia_kg_m2 = inertia;
  three.velocity_m_s = launch;
  three.pitch_rate_rad_s = spin;
  const std::vector<Sample> a = run([&](const SurfaceForces* f, Sample* out) {
    if (f) three.Step(Eigen::Vector2d(f->force_N.x(), f->force_N.z()), -f->moment_Nm.y(), dt);
    RigidMotion m;
    m.origin_m = Eigen::Vector3d(three.position_m.x(), 0, three.position_m.y());
    m.velocity_m_s = Eigen::Vector3d(three.velocity_m_s.x(), 0, three.velocity_m_s.y());
    m.acceleration_m_s2 = Eigen::Vector3d(three.acceleration_m_s2.x(), 0, three.acceleration_m_s2.y());
    m.rotation = PitchRotation(three.pitch_rad);
    m.angular_velocity_rad_s = Eigen::Vector3d(0, -three.pitch_rate_rad_s, 0);
    m.angular_acceleration_rad_s2 = Eigen::Vector3d(0, -three.pitch_acceleration_rad_s2, 0);
    *out = {m.origin_m, m.velocity_m_s, three.pitch_rad, three.pitch_rate_rad_s, 0.0};
    return m;
  });
  auto run_six = [&](bool in_plane) {
    FreeBody6Dof six;
    six.mass_kg = mass;
    six.inertia_in_body_kg_m2 = inertia * Eigen::Matrix3d::Identity();
    six.velocity_m_s = Eigen::Vector3d(launch.x(), 0, launch.y());
    six.angular_velocity_in_body_rad_s = Eigen::Vector3d(0, -spin, 0);
    return run([&](const SurfaceForces* f, Sample* out) {
      if (f && in_plane)
        six.Step(Eigen::Vector3d(f->force_N.x(), 0, f->force_N.z()), Eigen::Vector3d(0, f->moment_Nm.y(), 0), dt);
      else if (f)
        six.Step(f->force_N, f->moment_Nm, dt);
      const RigidMotion m = six.Motion();
      const BodyAttitude attitude = BodyAttitudeOf(m.rotation);
      const Eigen::Vector3d w = six.angular_velocity_in_body_rad_s;
      *out = {m.origin_m, m.velocity_m_s, attitude.pitch_rad, -w.y(),
              std::max({std::abs(six.position_m.y()) / R, std::abs(six.velocity_m_s.y()) / launch.norm(),
                        std::abs(w.x()) / spin, std::abs(w.z()) / spin, std::abs(attitude.roll_rad),
                        std::abs(attitude.yaw_rad)})};
      return m;
    });
  };
  struct Difference {
    double in_plane = 0, lateral = 0;
  };
  auto compare = [&](const std::vector<Sample>& b) {
    Difference d;
    for (size_t n = 0; n < a.size(); ++n) {
      auto xz = [](const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.z()); };
      d.in_plane = std::max({d.in_plane, (xz(a[n].position) - xz(b[n].position)).norm() / R,
                             (xz(a[n].velocity) - xz(b[n].velocity)).norm() / launch.norm(),
                             std::abs(a[n].pitch - b[n].pitch), std::abs(a[n].pitch_rate - b[n].pitch_rate) / spin});
      d.lateral = std::max(d.lateral, b[n].lateral);
    }
    return d;
  };
  const Difference planar = compare(run_six(true)), full = compare(run_six(false));
  std::printf("3DoF: speed %.4f -> %.4f m/s, spin %.4f -> %.4f rad/s; 6DoF - 3DoF (relative): in-plane loads %.2g "
              "(lateral %.2g), all loads %.2g (lateral %.2g)\n",
              launch.norm(), a.back().velocity.norm(), spin, a.back().pitch_rate, planar.in_plane, planar.lateral,
              full.in_plane, full.lateral);
  EXPECT_LT(a.back().velocity.norm(), 0.97 * launch.norm());  // the flow acted: drag
  EXPECT_LT(a.back().pitch_rate, 0.99 * spin);               // and the viscous torque
  EXPECT_LT(planar.in_plane, 1e-8);
  EXPECT_LT(planar.lateral, 1e-14);
  EXPECT_LT(full.in_plane, 1e-8);
  EXPECT_LT(full.lateral, 1e-4);
}

}  // namespace
}  // namespace hoverlab::cfd
