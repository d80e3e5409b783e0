#include "sim/flight/two_body_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

Eigen::Vector2d Rotate(double theta, const Eigen::Vector2d& d) {
  return {std::cos(theta) * d.x() - std::sin(theta) * d.y(), std::sin(theta) * d.x() + std::cos(theta) * d.y()};
}

// MODEL.md's M(q) q̈ + c = Q assembled term by term, independently of the 2×2 elimination.
struct Lagrangian {
  Eigen::Matrix4d M;
  Eigen::Vector4d rhs;  // Q − c with T_h left out
};

Lagrangian Assemble(const ReducedModel& p, const FlightState<double>& y, const ExternalLoad<double>& load) {
  const double m_b = p.body_mass_kg, m_w = p.wing_mass_kg, m = m_b + m_w, g = p.gravity_m_s2;
  const Eigen::Vector2d rb = Rotate(y[kBodyPitch], p.body_com_in_body_m);
  const Eigen::Vector2d rw = Rotate(y[kStrokePlane], p.wing_com_in_stroke_plane_m);
  const Eigen::Vector2d e_b = Rotate(y[kBodyPitch] + std::numbers::pi / 2, p.body_com_in_body_m);
  const Eigen::Vector2d e_w = Rotate(y[kStrokePlane] + std::numbers::pi / 2, p.wing_com_in_stroke_plane_m);
  Lagrangian L;
  L.M.setZero();
  L.M(0, 0) = L.M(1, 1) = m;
  L.M.block<2, 1>(0, 2) = m_b * e_b;
  L.M.block<2, 1>(0, 3) = m_w * e_w;
  L.M.block<1, 2>(2, 0) = m_b * e_b.transpose();
  L.M.block<1, 2>(3, 0) = m_w * e_w.transpose();
  L.M(2, 2) = p.body_inertia_kg_m2 + m_b * p.body_com_in_body_m.squaredNorm();
  L.M(3, 3) = p.wing_inertia_kg_m2 + m_w * p.wing_com_in_stroke_plane_m.squaredNorm();
  const Eigen::Vector2d c_xz = -m_b * std::pow(y[kBodyPitchRate], 2) * rb - m_w * std::pow(y[kStrokePlaneRate], 2) * rw;
  // Aerodynamics at the hinge (stroke-plane frame), rotated to the lab.
  const Eigen::Vector2d v(y[kHingeXRate], y[kHingeZRate]);
  const Eigen::Vector2d uw = Rotate(-y[kStrokePlane], v);
  const Eigen::Vector3d motion(uw.x(), uw.y(), y[kStrokePlaneRate]);
  const Eigen::Vector2d F =
      Rotate(y[kStrokePlane], p.trim_force_in_stroke_plane_N + p.D_F * motion) + load.force_in_lab_N;
  const double M_a = p.trim_moment_Nm + (p.D_M * motion)(0) + load.moment_Nm;
  L.rhs << F.x() - c_xz.x(), F.y() - m * g - c_xz.y(), -m_b * g * e_b.y(), -m_w * g * e_w.y() + M_a;
  return L;
}

FlightState<double> RandomState(const ReducedModel& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  FlightState<double> y;
  y << u(rng), u(rng), p.body_pitch0_rad + u(rng), p.stroke_plane0_rad + u(rng), u(rng), u(rng), 10 * u(rng),
      30 * u(rng);
  return y;
}

TEST(TwoBodyDynamicsTest, FreeHingeMatchesTheLagrangianMassMatrixForm) {
  const ReducedModel p = testing::DefaultReducedModel();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const FlightState<double> y = RandomState(p, rng);
    ExternalLoad<double> load;
    load.force_in_lab_N = Eigen::Vector2d(1e-3, -2e-3);
    load.moment_Nm = 3e-5;
    const double T_h = 1e-4 * (trial - 10);
    const FlightDynamics<double> d = EvaluateFlightDynamics(p, y, HingeMode::kFree, T_h, load);
    Lagrangian L = Assemble(p, y, load);
    L.rhs += Eigen::Vector4d(0, 0, -T_h, T_h);
    const Eigen::Vector4d qdd = L.M.fullPivLu().solve(L.rhs);
    // The mass matrix's condition number is ~1e6 (grams against 1e-8 kg m² inertias): 1e-9 relative.
    EXPECT_LT((d.derivative.tail<4>() - qdd).norm(), 1e-9 * qdd.norm()) << trial;
    EXPECT_EQ(d.derivative.head<4>(), y.tail<4>());
  }
}

TEST(TwoBodyDynamicsTest, ConstraintTorquesSolveTheSaddlePointSystem) {
  // [M −B; Sᵀ 0] [q̈; T_h] = [Q − c; 0], B = (0, 0, −1, 1) the hinge torque's action, S the constraint.
  const ReducedModel p = testing::DefaultReducedModel();
  std::mt19937 rng(5);
  for (HingeMode mode : {HingeMode::kLocked, HingeMode::kStrokePlaneHeld}) {
    for (int trial = 0; trial < 10; ++trial) {
      FlightState<double> y = RandomState(p, rng);
      if (mode == HingeMode::kLocked) y[kStrokePlaneRate] = y[kBodyPitchRate];
      if (mode == HingeMode::kStrokePlaneHeld) y[kStrokePlaneRate] = 0;
      const FlightDynamics<double> d = EvaluateFlightDynamics(p, y, mode, 0.0, ExternalLoad<double>{});
      const Lagrangian L = Assemble(p, y, ExternalLoad<double>{});
      Eigen::Matrix<double, 5, 5> K = Eigen::Matrix<double, 5, 5>::Zero();
      K.topLeftCorner<4, 4>() = L.M;
      K.block<4, 1>(0, 4) = -Eigen::Vector4d(0, 0, -1, 1);
      K(4, 3) = 1;
      if (mode == HingeMode::kLocked) K(4, 2) = -1;
      Eigen::Matrix<double, 5, 1> rhs;
      rhs << L.rhs, 0;
      const Eigen::Matrix<double, 5, 1> x = K.fullPivLu().solve(rhs);
      EXPECT_LT((d.derivative.tail<4>() - x.head<4>()).norm(), 1e-9 * x.head<4>().norm());
      EXPECT_NEAR(d.hinge_torque_Nm, x[4], 1e-9 * std::abs(x[4]));
    }
  }
}

// RK4 on the bare dynamics with no aerodynamics and no hinge torque.
double EnergyDrift(const ReducedModel& p, HingeMode mode, FlightState<double> y, double h, double duration) {
  const double e0 = MechanicalEnergy(p, y);
  auto f = [&](const FlightState<double>& s) {
    return EvaluateFlightDynamics(p, s, mode, 0.0, ExternalLoad<double>{}).derivative;
  };
  double worst = 0;
  for (int n = 0; n < static_cast<int>(std::lround(duration / h)); ++n) {
    const FlightState<double> k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    worst = std::max(worst, std::abs(MechanicalEnergy(p, y) - e0));
  }
  return worst;
}

TEST(TwoBodyDynamicsTest, EnergyIsConservedWithAerodynamicsAndControlOff) {
  ReducedModel p = testing::DefaultReducedModel();
  p.trim_force_in_stroke_plane_N.setZero();
  p.trim_moment_Nm = 0;
  p.D_F.setZero();
  p.D_M.setZero();
  // A falling, tumbling moth: the body and the wings spin against each other.
  FlightState<double> y = FlightState<double>::Zero();
  y[kBodyPitch] = p.body_pitch0_rad;
  y[kStrokePlane] = p.stroke_plane0_rad;
  y[kHingeXRate] = 0.3;
  y[kBodyPitchRate] = 20;
  y[kStrokePlaneRate] = -60;
  const double scale = p.total_mass_kg() * p.gravity_m_s2 * p.wing_length_m;  // energies of m g L
  for (HingeMode mode : {HingeMode::kFree, HingeMode::kLocked}) {
    if (mode == HingeMode::kLocked) y[kStrokePlaneRate] = y[kBodyPitchRate];
    const double h = p.period_s / 10;  // coarse enough that the error is the method's, not round-off
    const double coarse = EnergyDrift(p, mode, y, h, 0.4), fine = EnergyDrift(p, mode, y, h / 2, 0.4);
    EXPECT_LT(coarse, 1e-6 * scale);
    // Integrator accuracy: the drift of a fourth-order method falls 16-fold per halving.
    EXPECT_GT(coarse / fine, 10.0);
    EXPECT_LT(coarse / fine, 24.0);
  }
}

}  // namespace
}  // namespace hoverlab
