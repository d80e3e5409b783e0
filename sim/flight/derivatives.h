// Stability derivatives by the study's procedure (MODEL.md): the cycle-averaged force F̄_s and
// moment M̄ (about the hinge, stroke-plane frame) of the flapping wings at the trim state and at
// states perturbed by ±δu, ±δw (hinge velocity) and ±δq (pitch rate), one at a time, and central
// differences:  X_u = (F̄_x(+δu) − F̄_x(−δu)) / (2δu), and so on. The central difference is
// second-order: halving δ changes a smooth derivative by a quarter of its O(δ²) error.
// The differencing is one function of the cycle means (CentralDifferenceDerivatives); the
// quasi-steady blade elements (here) and the CFD (sim/cfd/cfd_derivatives.h) supply them.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "sim/flight/aero_derivatives.h"
#include "sim/flight/quasi_steady.h"

namespace hoverlab {

// The steps of the central differences (MODEL.md: 0.01 m/s, 0.01 m/s, 0.01 rad/s).
struct DerivativeSteps {
  double delta_u_m_s = 0.01, delta_w_m_s = 0.01, delta_q_rad_s = 0.01;
  void Check() const;  // throws InputError for non-positive deltas
};

// The cycle means at the trim state plus PERTURBATION (u, w in the stroke-plane frame, q):
// (F̄_s,x, F̄_s,z, M̄) in N, N, N·m, nose-up positive, about the hinge.
using CycleMeanFunction = std::function<Eigen::Vector3d(const BodyMotion& perturbation)>;

// Evaluates MEAN seven times, in this order: trim, +δu, −δu, +δw, −δw, +δq, −δq, and returns the
// trim values, the central differences and the deltas (aero and model are the caller's to fill).
AeroDerivatives CentralDifferenceDerivatives(const CycleMeanFunction& mean, const DerivativeSteps& steps);

struct DerivativeOptions : DerivativeSteps {
  // The integrand jumps where α passes 90° (the Dickinson fit has C_L(90°) = 0.10, and lift
  // changes side there), so cycle means converge only at first order in the sample spacing;
  // 4096 phases keep the derivatives' noise well below 1 % (halving the deltas moves none by
  // more than 0.4 %).
  int cycle_samples = 4096;
  QuasiSteadyOptions aero;
  void Check() const;  // the deltas, and at least 8 samples
};

// MODEL at rest is the reference state (trim it first for a meaningful F_s*, M*).
AeroDerivatives QuasiSteadyDerivatives(const MothModel& model, const DerivativeOptions& options = {});

}  // namespace hoverlab
