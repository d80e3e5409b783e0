// The explicit rigid-body coupling: the free body's integrator, the moth's two-body dynamics
// with CFD loads, and the moth's parts placed by the flight state.
#include "sim/cfd/rigid_body_coupling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/cfd/moth_bodies.h"
#include "sim/model/mass_properties.h"

namespace hoverlab::cfd {
namespace {

const std::string kModel = std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json";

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
    ControllerSettings settings;
    settings.type = type;
    settings.G_C_star = 0.2;
    settings.G_V_star = 0.1;
    settings.t_C_star = 0.1;
    settings.t_V_star = 1;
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

}  // namespace
}  // namespace hoverlab::cfd
