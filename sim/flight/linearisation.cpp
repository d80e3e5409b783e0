#include "sim/flight/linearisation.h"

#include <ceres/jet.h>

#include "sim/flight/two_body_dynamics.h"

namespace hoverlab {

OpenLoopJacobian JacobianAtTrim(const ReducedModel& model, HingeMode mode) {
  using Jet = ceres::Jet<double, 9>;  // 8 states and the hinge torque
  FlightState<Jet> y;
  for (int i = 0; i < 8; ++i) y[i] = Jet(0.0, i);
  y[kBodyPitch].a = model.body_pitch0_rad;
  y[kStrokePlane].a = model.stroke_plane0_rad;
  const Jet hinge_torque(model.trim_hinge_torque_Nm, 8);
  const FlightDynamics<Jet> d = EvaluateFlightDynamics(model, y, mode, hinge_torque, ExternalLoad<Jet>{});
  OpenLoopJacobian jacobian;
  for (int i = 0; i < 8; ++i) {
    jacobian.f[i] = d.derivative[i].a;
    jacobian.A.row(i) = d.derivative[i].v.head<8>().transpose();
    jacobian.b[i] = d.derivative[i].v[8];
  }
  return jacobian;
}

LinearDelaySystem LinearisedClosedLoop(const ReducedModel& model, const ControllerSettings& controller) {
  const OpenLoopJacobian J = JacobianAtTrim(model, HingeModeOf(controller.type));
  LinearDelaySystem system;
  if (controller.type == ControllerType::kNeurosensory) {
    // Drop (x_h, z_h): the remaining states are y[2 … 7].
    system.A0 = J.A.bottomRightCorner<6, 6>();
    const Eigen::MatrixXd B = J.b.tail<6>();
    const NeurosensoryGains<double> gains = GainsInSi(controller, model);
    DelayTerm rate{gains.t_C_s, B, Eigen::MatrixXd::Zero(1, 6)};
    rate.C(0, kStrokePlaneRate - 2) = -gains.G_C;
    DelayTerm angle{gains.t_V_s, B, Eigen::MatrixXd::Zero(1, 6)};
    angle.C(0, kStrokePlane - 2) = -gains.G_V;
    system.terms = {rate, angle};
    return system;
  }
  // Constrained: reduced r = (θ_b, ẋ_h, ż_h, θ̇_b) embedded in y, then the rows of the same states.
  const double follows = controller.type == ControllerType::kOpenLoop ? 1.0 : 0.0;
  Eigen::Matrix<double, 8, 4> E = Eigen::Matrix<double, 8, 4>::Zero();
  E(kBodyPitch, 0) = 1;
  E(kStrokePlane, 0) = follows;
  E(kHingeXRate, 1) = 1;
  E(kHingeZRate, 2) = 1;
  E(kBodyPitchRate, 3) = 1;
  E(kStrokePlaneRate, 3) = follows;
  const Eigen::Matrix<double, 8, 4> AE = J.A * E;
  system.A0.resize(4, 4);
  system.A0.row(0) = AE.row(kBodyPitch);
  system.A0.row(1) = AE.row(kHingeXRate);
  system.A0.row(2) = AE.row(kHingeZRate);
  system.A0.row(3) = AE.row(kBodyPitchRate);
  return system;
}

}  // namespace hoverlab
