#include "sim/flight/reduced_model.h"

#include <cmath>
#include <vector>

namespace hoverlab {

ReducedModel MakeReducedModel(const MothModel& moth, const MassProperties& mass, const AeroDerivatives& derivatives) {
  ReducedModel model;
  model.gravity_m_s2 = moth.gravity_m_s2;
  model.period_s = moth.period_s;
  model.wing_length_m = moth.wing.length_m;
  model.body_mass_kg = mass.body_mass_kg;
  model.wing_mass_kg = mass.wing_pair_mass_kg;
  model.body_com_in_body_m = mass.body_com_in_body_m;
  model.wing_com_in_stroke_plane_m = mass.wing_pair_com_in_stroke_plane_m;
  model.body_inertia_kg_m2 = mass.body_pitch_inertia_kg_m2;
  model.wing_inertia_kg_m2 = mass.wing_pair_pitch_inertia_kg_m2;
  model.body_pitch0_rad = moth.body_pitch_rad;
  model.stroke_plane0_rad = moth.stroke_plane_rad;
  model.D_F = derivatives.D_F;
  model.D_M = derivatives.D_M;
  SetEquilibriumTrim(&model);
  return model;
}

void SetEquilibriumTrim(ReducedModel* model) {
  const double g = model->gravity_m_s2, m = model->total_mass_kg();
  const double cb = std::cos(model->body_pitch0_rad), sb = std::sin(model->body_pitch0_rad);
  const double cw = std::cos(model->stroke_plane0_rad), sw = std::sin(model->stroke_plane0_rad);
  const Eigen::Vector2d& d_b = model->body_com_in_body_m;
  const Eigen::Vector2d& d_w = model->wing_com_in_stroke_plane_m;
  // e_z = ∂(R(θ) d)_z/∂θ = (R(θ) d)_x.
  const double e_b_z = cb * d_b.x() - sb * d_b.y();
  const double e_w_z = cw * d_w.x() - sw * d_w.y();
  // F_s* = R(θ_w0)ᵀ (0, m g).
  model->trim_force_in_stroke_plane_N = Eigen::Vector2d(sw * m * g, cw * m * g);
  model->trim_hinge_torque_Nm = -model->body_mass_kg * g * e_b_z;
  model->trim_moment_Nm = model->wing_mass_kg * g * e_w_z - model->trim_hinge_torque_Nm;
}

Eigen::Vector2d ZeroDriftReleaseVelocity(const ReducedModel& model, int phases) {
  if (!model.periodic_aero || phases < 1) return Eigen::Vector2d::Zero();
  const double dt = model.period_s / phases;
  std::vector<Eigen::Vector2d> force(phases);  // F_s at the midpoints (k + ½) dt
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int k = 0; k < phases; ++k) {
    force[k] = model.periodic_aero((k + 0.5) * dt, 0, 0, 0).head<2>();
    mean += force[k] / phases;
  }
  const double c = std::cos(model.stroke_plane0_rad), s = std::sin(model.stroke_plane0_rad);
  // V(t) = ∫₀ᵗ a': its trapezoidal mean over the nodes k dt, k = 0 … phases.
  Eigen::Vector2d v = Eigen::Vector2d::Zero(), v_mean = Eigen::Vector2d::Zero();
  for (int k = 0; k < phases; ++k) {
    const Eigen::Vector2d f = force[k] - mean;
    const Eigen::Vector2d a(c * f.x() - s * f.y(), s * f.x() + c * f.y());
    const Eigen::Vector2d next = v + a * (dt / model.total_mass_kg());
    v_mean += 0.5 * (v + next) / phases;
    v = next;
  }
  return -v_mean;
}

}  // namespace hoverlab
