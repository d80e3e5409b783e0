#include "sim/cfd/six_dof_dynamics.h"

#include <Eigen/LU>
#include <Eigen/Cholesky>
#include <cmath>

#include "sim/cfd/rigid_motion.h"

namespace hoverlab::cfd {
namespace {

using Jacobian = Eigen::Matrix<double, 3, 7>;  // columns: v_h (3), ω (3), φ̇
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

const Eigen::Vector3d kY(0, 1, 0);

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(),  //
      a.z(), 0, -a.x(),   //
      -a.y(), a.x(), 0;
  return s;
}

Eigen::Vector3d In3d(const Eigen::Vector2d& xz) { return Eigen::Vector3d(xz.x(), 0, xz.y()); }

// The quantities of the file comment at state Y.
struct Kinematics {
  Eigen::Matrix3d R_b, P;
  Eigen::Vector3d omega, Omega, d_b, r, omega_W;
  double phi_rate = 0;
  Eigen::Vector3d v_B, v_W;
};

Kinematics KinematicsOf(const SixDofMothModel& model, const SixDofState& y) {
  Kinematics k;
  k.R_b = AttitudeOf(y).toRotationMatrix();
  k.P = PitchRotation(y[kSixHingeAngle]);
  k.omega = y.segment<3>(kSixAngularVelocity);
  k.phi_rate = y[kSixHingeAngleRate];
  k.Omega = k.omega - k.phi_rate * kY;
  k.d_b = In3d(model.planar.body_com_in_body_m);
  k.r = k.P * In3d(model.planar.wing_com_in_stroke_plane_m);
  k.omega_W = k.P.transpose() * k.omega - k.phi_rate * kY;
  const Eigen::Vector3d v_h = y.segment<3>(kSixHingeVelocity);
  k.v_B = v_h + k.R_b * k.omega.cross(k.d_b);
  k.v_W = v_h + k.R_b * k.Omega.cross(k.r);
  return k;
}

}  // namespace

SixDofMothModel MakeSixDofMothModel(const ReducedModel& planar, const MassProperties& mass) {
  SixDofMothModel m;
  m.planar = planar;
  m.body_inertia_in_body_kg_m2 = mass.body_inertia_in_body_kg_m2;
  m.wing_inertia_in_stroke_plane_kg_m2 = mass.wing_pair_inertia_in_stroke_plane_kg_m2;
  return m;
}

Eigen::Vector4d QuaternionRate(const Eigen::Vector4d& q, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d v = q.tail<3>();
  Eigen::Vector4d rate;
  rate[0] = -0.5 * v.dot(omega);
  rate.tail<3>() = 0.5 * (q[0] * omega + v.cross(omega));
  return rate;
}

Eigen::Quaterniond AttitudeOf(const SixDofState& y) {
  return Eigen::Quaterniond(y[kSixAttitude], y[kSixAttitude + 1], y[kSixAttitude + 2], y[kSixAttitude + 3])
      .normalized();
}

Eigen::Matrix3d LabFromStrokePlane(const SixDofState& y) {
  return AttitudeOf(y).toRotationMatrix() * PitchRotation(y[kSixHingeAngle]);
}

SixDofDynamics EvaluateSixDofDynamics(const SixDofMothModel& model, const SixDofState& y, HingeMode mode,
                                      double hinge_torque_Nm, const SixDofLoads& loads) {
  const ReducedModel& p = model.planar;
  const double m_b = p.body_mass_kg, m_w = p.wing_mass_kg;
  const Eigen::Matrix3d& I_B = model.body_inertia_in_body_kg_m2;
  const Eigen::Matrix3d& I_W = model.wing_inertia_in_stroke_plane_kg_m2;
  const Kinematics k = KinematicsOf(model, y);
  const Eigen::Vector3d gravity(0, 0, -p.gravity_m_s2);

  Jacobian A_B = Jacobian::Zero(), A_W = Jacobian::Zero(), B_B = Jacobian::Zero(), B_W = Jacobian::Zero();
  A_B.leftCols<3>().setIdentity();
  A_B.middleCols<3>(3) = -k.R_b * Skew(k.d_b);
  A_W.leftCols<3>().setIdentity();
  A_W.middleCols<3>(3) = -k.R_b * Skew(k.r);
  A_W.col(6) = -k.R_b * kY.cross(k.r);
  B_B.middleCols<3>(3).setIdentity();
  B_W.middleCols<3>(3) = k.P.transpose();
  B_W.col(6) = -kY;
  const Eigen::Vector3d a0_B = k.R_b * k.omega.cross(k.omega.cross(k.d_b));
  const Eigen::Vector3d a0_W =
      k.R_b * (k.omega.cross(k.Omega.cross(k.r)) + k.Omega.cross((-k.phi_rate * kY).cross(k.r)));
  const Eigen::Vector3d alpha0_W = k.phi_rate * kY.cross(k.P.transpose() * k.omega);

  const Matrix7d M = m_b * A_B.transpose() * A_B + m_w * A_W.transpose() * A_W + B_B.transpose() * I_B * B_B +
                     B_W.transpose() * I_W * B_W;
  Vector7d Q;
  Q.head<3>() = loads.force_in_lab_N;
  Q.segment<3>(3) = k.R_b.transpose() * (loads.body_moment_in_lab_Nm + loads.wing_moment_in_lab_Nm);
  Q[6] = -kY.dot(k.R_b.transpose() * loads.wing_moment_in_lab_Nm);
  const Vector7d rhs = Q + m_b * A_B.transpose() * (gravity - a0_B) + m_w * A_W.transpose() * (gravity - a0_W) -
                       B_B.transpose() * k.omega.cross(I_B * k.omega) -
                       B_W.transpose() * (I_W * alpha0_W + k.omega_W.cross(I_W * k.omega_W));

  SixDofDynamics out;
  Vector7d accel = Vector7d::Zero();
  switch (mode) {
    case HingeMode::kFree: {
      Vector7d b = rhs;
      b[6] += hinge_torque_Nm;
      accel = M.ldlt().solve(b);
      out.hinge_torque_Nm = hinge_torque_Nm;
      break;
    }
    case HingeMode::kLocked:
      accel.head<6>() = M.topLeftCorner<6, 6>().ldlt().solve(rhs.head<6>());
      out.hinge_torque_Nm = M.row(6).head<6>().dot(accel.head<6>()) - rhs[6];
      break;
    case HingeMode::kStrokePlaneHeld: {
      // s = ẑ·R_b u with u = P x̂: s̈ = J ν̇ + s̈⁰, and θ̈_w = 0 ⇔ s̈ + s θ̇_w² = 0.
      const Eigen::Vector3d u = k.P.col(0), z_in_body = k.R_b.transpose().col(2);
      const Eigen::Vector3d n = u.cross(z_in_body);
      const double s = z_in_body.dot(u);
      const double s_dot = z_in_body.dot(k.Omega.cross(u));
      const double s_ddot0 =
          z_in_body.dot(k.omega.cross(k.Omega.cross(u)) + k.Omega.cross((-k.phi_rate * kY).cross(u)));
      const double theta_rate = s_dot / std::sqrt(1 - s * s);
      Eigen::Matrix<double, 8, 8> K = Eigen::Matrix<double, 8, 8>::Zero();
      K.topLeftCorner<7, 7>() = M;
      K(6, 7) = -1;
      K.block<1, 3>(7, 3) = n.transpose();
      K(7, 6) = -n.y();
      Eigen::Matrix<double, 8, 1> b;
      b.head<7>() = rhs;
      b[7] = -(s_ddot0 + s * theta_rate * theta_rate);
      const Eigen::Matrix<double, 8, 1> x = K.partialPivLu().solve(b);
      accel = x.head<7>();
      out.hinge_torque_Nm = x[7];
      break;
    }
  }
  out.derivative.segment<3>(kSixHinge) = y.segment<3>(kSixHingeVelocity);
  out.derivative.segment<4>(kSixAttitude) = QuaternionRate(y.segment<4>(kSixAttitude), k.omega);
  out.derivative[kSixHingeAngle] = k.phi_rate;
  out.derivative.segment<3>(kSixHingeVelocity) = accel.head<3>();
  out.derivative.segment<3>(kSixAngularVelocity) = accel.segment<3>(3);
  out.derivative[kSixHingeAngleRate] = accel[6];
  return out;
}

double SixDofEnergy(const SixDofMothModel& model, const SixDofState& y) {
  const ReducedModel& p = model.planar;
  const Kinematics k = KinematicsOf(model, y);
  const double kinetic = 0.5 * p.body_mass_kg * k.v_B.squaredNorm() + 0.5 * p.wing_mass_kg * k.v_W.squaredNorm() +
                         0.5 * k.omega.dot(model.body_inertia_in_body_kg_m2 * k.omega) +
                         0.5 * k.omega_W.dot(model.wing_inertia_in_stroke_plane_kg_m2 * k.omega_W);
  const double z_h = y[kSixHinge + 2];
  const double potential = p.gravity_m_s2 * (p.body_mass_kg * (z_h + (k.R_b * k.d_b).z()) +
                                             p.wing_mass_kg * (z_h + (k.R_b * k.r).z()));
  return kinetic + potential;
}

SixDofState SixDofStateFromPlanar(const FlightState<double>& planar) {
  SixDofState y = SixDofState::Zero();
  y.segment<3>(kSixHinge) = Eigen::Vector3d(planar[kHingeX], 0, planar[kHingeZ]);
  // P(θ_b) is a rotation by −θ_b about y.
  y[kSixAttitude] = std::cos(0.5 * planar[kBodyPitch]);
  y[kSixAttitude + 2] = -std::sin(0.5 * planar[kBodyPitch]);
  y[kSixHingeAngle] = planar[kStrokePlane] - planar[kBodyPitch];
  y.segment<3>(kSixHingeVelocity) = Eigen::Vector3d(planar[kHingeXRate], 0, planar[kHingeZRate]);
  y[kSixAngularVelocity + 1] = -planar[kBodyPitchRate];
  y[kSixHingeAngleRate] = planar[kStrokePlaneRate] - planar[kBodyPitchRate];
  return y;
}

StrokePlanePitch StrokePlanePitchOf(const SixDofState& y) {
  const Eigen::Matrix3d R_b = AttitudeOf(y).toRotationMatrix();
  const Eigen::Vector3d u = PitchRotation(y[kSixHingeAngle]).col(0);
  const Eigen::Vector3d a = R_b * u;
  const Eigen::Vector3d Omega = y.segment<3>(kSixAngularVelocity) - y[kSixHingeAngleRate] * kY;
  const Eigen::Vector3d a_dot = R_b * Omega.cross(u);
  const double horizontal = std::hypot(a.x(), a.y());
  return {std::atan2(a.z(), horizontal), a_dot.z() / horizontal};
}

BodyAttitude BodyAttitudeOf(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d x = R.col(0);
  BodyAttitude a;
  a.pitch_rad = std::atan2(x.z(), std::hypot(x.x(), x.y()));
  a.yaw_rad = std::atan2(x.y(), x.x());
  const Eigen::Matrix3d roll =
      (Eigen::AngleAxisd(a.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * PitchRotation(a.pitch_rad))
          .transpose() *
      R;
  a.roll_rad = std::atan2(roll(2, 1), roll(1, 1));
  return a;
}

}  // namespace hoverlab::cfd
