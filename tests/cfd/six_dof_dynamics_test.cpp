// The 6DoF moth's equations: in its plane of symmetry they are MODEL.md's two-body equations
// (two_body_dynamics.h, derived independently by Lagrange), and out of it they conserve energy
// and keep the idealised controller's constraint.
#include "sim/cfd/six_dof_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/cfd/rigid_body_coupling.h"
#include "sim/model/mass_properties.h"

namespace hoverlab::cfd {
namespace {

const std::string kShippedMoth = std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json";

SixDofMothModel ShippedMoth() {
  const MothModel moth = LoadMothModel(kShippedMoth);
  const MassProperties mass = ComputeMassProperties(moth);
  return MakeSixDofMothModel(MakeCfdFlightModel(moth, mass), mass);
}

// A planar state away from the posture, moving in every longitudinal coordinate.
FlightState<double> MovingPlanarState(const ReducedModel& p) {
  FlightState<double> y;
  y << 0.003, -0.002, p.body_pitch0_rad + 0.2, p.stroke_plane0_rad - 0.1, 0.12, -0.3, 2.5, -4.0;
  return y;
}

// One evaluation of the accelerations, all three hinge modes, against EvaluateFlightDynamics with
// the same loads (the CFD coupling's M_b trick of rigid_body_coupling.h on the 3DoF side). Both
// are double-precision solves of well-conditioned systems (the masses' and inertias' scales
// differ by ≈ 1e4, the tolerance is 1e-10 relative): round-off.
TEST(SixDofDynamicsTest, PlanarMotionIsTheTwoBodyModel) {
  const SixDofMothModel model = ShippedMoth();
  const ReducedModel& p = model.planar;
  FlightState<double> y = MovingPlanarState(p);
  const double F_x = 3e-3, F_z = 0.014, M_w = 2e-5, M_b = -1e-5, T_h = 4e-6;
  for (HingeMode mode : {HingeMode::kFree, HingeMode::kLocked, HingeMode::kStrokePlaneHeld}) {
    if (mode == HingeMode::kStrokePlaneHeld) y[kStrokePlaneRate] = 0;  // the constraint's state
    if (mode == HingeMode::kLocked) y[kStrokePlaneRate] = y[kBodyPitchRate];
    ExternalLoad<double> load;
    load.force_in_lab_N = Eigen::Vector2d(F_x, F_z);
    load.moment_Nm = M_w + M_b;
    const FlightDynamics<double> planar = EvaluateFlightDynamics(p, y, mode, T_h - M_b, load);
    SixDofLoads loads;
    loads.force_in_lab_N = Eigen::Vector3d(F_x, 0, F_z);
    loads.wing_moment_in_lab_Nm = Eigen::Vector3d(0, -M_w, 0);  // nose-up is a rotation about −y
    loads.body_moment_in_lab_Nm = Eigen::Vector3d(0, -M_b, 0);
    const SixDofDynamics six = EvaluateSixDofDynamics(model, SixDofStateFromPlanar(y), mode, T_h, loads);
    const SixDofState& d = six.derivative;
    const double a_scale = std::abs(planar.derivative[kHingeZRate]) + std::abs(planar.derivative[kHingeXRate]);
    const double alpha_scale = std::abs(planar.derivative[kBodyPitchRate]) + std::abs(planar.derivative[kStrokePlaneRate]);
    EXPECT_NEAR(d[kSixHingeVelocity], planar.derivative[kHingeXRate], 1e-10 * a_scale);
    EXPECT_NEAR(d[kSixHingeVelocity + 2], planar.derivative[kHingeZRate], 1e-10 * a_scale);
    EXPECT_NEAR(-d[kSixAngularVelocity + 1], planar.derivative[kBodyPitchRate], 1e-10 * alpha_scale);
    EXPECT_NEAR(d[kSixHingeAngleRate], planar.derivative[kStrokePlaneRate] - planar.derivative[kBodyPitchRate],
                1e-10 * alpha_scale);
    // The true hinge torque is the 3DoF's reported one plus M_b (rigid_body_coupling.h).
    EXPECT_NEAR(six.hinge_torque_Nm, planar.hinge_torque_Nm + M_b, 1e-10 * std::abs(T_h));
    // Nothing leaves the plane.
    EXPECT_EQ(d[kSixHingeVelocity + 1], 0.0);
    EXPECT_EQ(d[kSixAngularVelocity], 0.0);
    EXPECT_EQ(d[kSixAngularVelocity + 2], 0.0);
  }
  // The energies are the same function of the planar state.
  EXPECT_NEAR(SixDofEnergy(model, SixDofStateFromPlanar(y)), MechanicalEnergy(p, y),
              1e-12 * std::abs(MechanicalEnergy(p, y)));
}

// RK4 on the 15-vector, renormalising the quaternion (as CoupledMothFlight6Dof steps).
template <typename Rate>
void Integrate(SixDofState* y, double dt, int steps, Rate&& rate) {
  for (int n = 0; n < steps; ++n) {
    const SixDofState k1 = rate(*y), k2 = rate(*y + 0.5 * dt * k1), k3 = rate(*y + 0.5 * dt * k2),
                      k4 = rate(*y + dt * k3);
    *y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    y->segment<4>(kSixAttitude).normalize();
  }
}

// A tumbling moth (rolling, yawing, its hinge swinging) under gravity alone: no work is done, so
// the energy is conserved to the integrator's order; halving dt must cut the drift by ≈ 2⁴. With
// the hinge locked the constraint does no work either. This exercises every lateral term (the
// products of inertia, the gyroscopic terms, the wing's relative rotation) that the planar test
// cannot see.
TEST(SixDofDynamicsTest, TumblingMothConservesEnergyToFourthOrder) {
  const SixDofMothModel model = ShippedMoth();
  SixDofState y0 = SixDofStateFromPlanar(MovingPlanarState(model.planar));
  y0.segment<3>(kSixAngularVelocity) += Eigen::Vector3d(6.0, 0, -3.0);  // roll and yaw rates, rad/s
  y0[kSixHingeVelocity + 1] = 0.05;
  for (HingeMode mode : {HingeMode::kFree, HingeMode::kLocked}) {
    SixDofState start = y0;
    if (mode == HingeMode::kLocked) start[kSixHingeAngleRate] = 0;
    const double e0 = SixDofEnergy(model, start);
    const double kinetic = e0 - SixDofEnergy(model, [&] {
      SixDofState rest = start;
      rest.segment<7>(kSixHingeVelocity).setZero();
      return rest;
    }());
    auto rate = [&](const SixDofState& s) { return EvaluateSixDofDynamics(model, s, mode, 0.0, {}).derivative; };
    double drift[2];
    for (int level = 0; level < 2; ++level) {
      const double dt = 4e-3 / (1 << level);
      SixDofState y = start;
      Integrate(&y, dt, 50 << level, rate);  // 0.2 s
      drift[level] = std::abs(SixDofEnergy(model, y) - e0) / kinetic;
      // It did tumble: the roll is far from zero.
      EXPECT_GT(std::abs(BodyAttitudeOf(AttitudeOf(y).toRotationMatrix()).roll_rad), 0.2);
    }
    std::printf("mode %d: energy drift over 0.2 s / kinetic energy: %.3g (dt 4 ms), %.3g (dt 2 ms), ratio %.1f\n",
                static_cast<int>(mode), drift[0], drift[1], drift[0] / drift[1]);
    EXPECT_LT(drift[0], 1e-5);
    EXPECT_GT(drift[0] / drift[1], 10.0);  // 16 for fourth order
  }
}

// The idealised controller out of the plane: rolling and yawing, the stroke plane's pitch in the
// lab stays where it started (the constraint is imposed on θ̈_w, so θ_w drifts only by the
// integrator's error), and the hinge torque that holds it is finite and reported.
TEST(SixDofDynamicsTest, HeldStrokePlaneKeepsItsPitchWhileTheBodyTumbles) {
  const SixDofMothModel model = ShippedMoth();
  FlightState<double> planar = MovingPlanarState(model.planar);
  planar[kStrokePlaneRate] = 0;
  SixDofState y = SixDofStateFromPlanar(planar);
  // Roll and yaw rates, and the hinge rate that keeps θ̇_w = 0 at the start.
  y.segment<3>(kSixAngularVelocity) += Eigen::Vector3d(5.0, 0, 2.0);
  // Solve for the hinge rate that zeroes θ̇_w (θ̇_w is affine in φ̇).
  SixDofState probe = y;
  probe[kSixHingeAngleRate] += 1;
  const double slope = StrokePlanePitchOf(probe).rate_rad_s - StrokePlanePitchOf(y).rate_rad_s;
  y[kSixHingeAngleRate] -= StrokePlanePitchOf(y).rate_rad_s / slope;
  ASSERT_NEAR(StrokePlanePitchOf(y).rate_rad_s, 0.0, 1e-12);
  const double beta0 = StrokePlanePitchOf(y).angle_rad;
  auto rate = [&](const SixDofState& s) {
    return EvaluateSixDofDynamics(model, s, HingeMode::kStrokePlaneHeld, 0.0, {}).derivative;
  };
  Integrate(&y, 1e-4, 1000, rate);  // 0.1 s
  const BodyAttitude body = BodyAttitudeOf(AttitudeOf(y).toRotationMatrix());
  std::printf("after 0.1 s: roll %.1f deg, yaw %.1f deg, stroke plane %.6f deg (start %.6f)\n",
              body.roll_rad * 180 / std::numbers::pi, body.yaw_rad * 180 / std::numbers::pi,
              StrokePlanePitchOf(y).angle_rad * 180 / std::numbers::pi, beta0 * 180 / std::numbers::pi);
  EXPECT_GT(std::abs(body.roll_rad), 0.2);
  EXPECT_NEAR(StrokePlanePitchOf(y).angle_rad, beta0, 1e-8);
  EXPECT_NEAR(StrokePlanePitchOf(y).rate_rad_s, 0.0, 1e-7);
}

// The attitude angles invert their definition, and the stroke plane's pitch of a symmetric state
// is θ_b + φ.
TEST(SixDofDynamicsTest, AttitudeAnglesRoundTrip) {
  const double yaw = 0.4, pitch = 0.6, roll = -0.3;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            PitchRotation(pitch) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const BodyAttitude a = BodyAttitudeOf(R);
  EXPECT_NEAR(a.yaw_rad, yaw, 1e-14);
  EXPECT_NEAR(a.pitch_rad, pitch, 1e-14);
  EXPECT_NEAR(a.roll_rad, roll, 1e-14);
  // Right wing down for positive roll: the body's +y (left) axis rises.
  EXPECT_GT(BodyAttitudeOf(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix()).roll_rad, 0);
  FlightState<double> planar = FlightState<double>::Zero();
  planar[kBodyPitch] = 0.6;
  planar[kStrokePlane] = 0.35;
  planar[kBodyPitchRate] = 2;
  planar[kStrokePlaneRate] = -1;
  const SixDofState y = SixDofStateFromPlanar(planar);
  EXPECT_NEAR(StrokePlanePitchOf(y).angle_rad, 0.35, 1e-15);
  EXPECT_NEAR(StrokePlanePitchOf(y).rate_rad_s, -1, 1e-14);
  EXPECT_NEAR(BodyAttitudeOf(AttitudeOf(y).toRotationMatrix()).pitch_rad, 0.6, 1e-15);
  EXPECT_LT((LabFromStrokePlane(y) - PitchRotation(0.35)).norm(), 1e-15);
}

}  // namespace
}  // namespace hoverlab::cfd
