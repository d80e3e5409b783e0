// The closed loop linearised about the trim (hover at rest in the posture θ_b0, θ_w0), as a linear
// delay system for delay_roots.h:
//
//   ẏ = A y + b T_C,   A = ∂f/∂y,  b = ∂f/∂T_C  (f: two_body_dynamics.h with the controller's hinge mode),
//   neurosensory (paper Eq. 15):  T_C = −G_C θ̇_w(t − t_C) − G_V (θ_w(t − t_V) − θ_w0).
//
// A and b come from forward-mode automatic differentiation (ceres::Jet) of the very code that is
// integrated. The hinge position (x_h, z_h) is cyclic — its columns of A vanish and it adds two
// neutral modes — so the system returned drops it (MODEL.md): its state is (θ_b, θ_w, ẋ_h, ż_h,
// θ̇_b, θ̇_w) for the neurosensory controller and (θ_b, ẋ_h, ż_h, θ̇_b) for the constrained ones
// (open loop: θ_w − θ_b fixed; idealised: θ_w = θ_w0).
#pragma once

#include <Eigen/Core>

#include "sim/flight/controller.h"
#include "sim/flight/delay_roots.h"
#include "sim/flight/reduced_model.h"

namespace hoverlab {

struct OpenLoopJacobian {
  Eigen::Matrix<double, 8, 8> A;  // ∂f/∂y at the trim
  Eigen::Matrix<double, 8, 1> b;  // ∂f/∂T_h (zero for the constrained modes)
  Eigen::Matrix<double, 8, 1> f;  // f at the trim: zero for an equilibrium
};

OpenLoopJacobian JacobianAtTrim(const ReducedModel& model, HingeMode mode);

LinearDelaySystem LinearisedClosedLoop(const ReducedModel& model, const ControllerSettings& controller);

}  // namespace hoverlab
