#include "sim/flight/quasi_steady.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "sim/model/mass_properties.h"

namespace hoverlab {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d Mirror(Eigen::Vector3d v, double side) {
  v.y() *= side;
  return v;
}

// A strip's geometry at one instant: its point on the feathering axis, the span axis, and the
// chord towards the leading edge, all in the stroke-plane frame.
struct StripGeometry {
  Eigen::Vector3d point, span, chord;
};

StripGeometry Strip(const WingDescription& wing, const WingPose& pose, double r, double side) {
  const WingAxes axes = LeftWingAxes(pose.positional_rad, pose.elevation_rad, pose.feathering_rad);
  const Eigen::Vector3d root(0, wing.root_offset_m, 0);
  return {Mirror(root + r * axes.span, side), Mirror(axes.span, side), Mirror(axes.chord, side)};
}

}  // namespace

double LiftCoefficientDickinson1999(double alpha_deg) { return 0.225 + 1.58 * std::sin((2.13 * alpha_deg - 7.20) * kRadPerDeg); }
double DragCoefficientDickinson1999(double alpha_deg) { return 1.92 - 1.55 * std::cos((2.04 * alpha_deg - 9.82) * kRadPerDeg); }
double RotationalCoefficientSaneDickinson2002(double x0) { return kPi * (0.75 - x0); }

PoseFunction ModelPose(const MothModel& model) {
  return [&model](double t) {
    const double T = model.period_s;
    return WingPose{model.kinematics.positional.Value(t, T), model.kinematics.elevation.Value(t, T),
                    model.kinematics.feathering.Value(t, T)};
  };
}

WingLoads WingLoadsAt(const MothModel& model, const PoseFunction& pose, double t, const BodyMotion& motion,
                      double side, const QuasiSteadyOptions& options) {
  const WingDescription& wing = model.wing;
  const double rho = model.air_density_kg_m3;
  // Central differences with h = 1e-4 T: truncation (ωh)²/6 ≈ 7e-8, and rounding in the α rate
  // (|p| ε / h²) far below that; smaller steps make α̇ noisy.
  const double h = 1e-4 * model.period_s;
  // Five poses: velocities at t and t ± h by central differences, for α and its rate.
  const WingPose poses[5] = {pose(t - 2 * h), pose(t - h), pose(t), pose(t + h), pose(t + 2 * h)};
  const double c_rot = RotationalCoefficientSaneDickinson2002(wing.feathering_axis_chords);
  const Eigen::Vector3d body_velocity(motion.u_m_s, 0, motion.w_m_s);
  auto rigid_velocity = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(body_velocity + Eigen::Vector3d(-motion.q_rad_s * p.z(), 0, motion.q_rad_s * p.x()));
  };
  // The angle of attack of a strip, folded to [0, π/2], and the side its lift goes to.
  struct Incidence {
    double alpha;
    Eigen::Vector3d v_perp, lift_direction;
    bool valid;
  };
  auto incidence = [&](const StripGeometry& g, const Eigen::Vector3d& v) {
    Incidence in{0, v - v.dot(g.span) * g.span, Eigen::Vector3d::Zero(), false};
    const double speed = in.v_perp.norm();
    if (speed < 1e-12) return in;
    const Eigen::Vector3d v_hat = in.v_perp / speed;
    const double cos_a = std::clamp(g.chord.dot(v_hat), -1.0, 1.0);
    const double alpha = std::acos(cos_a);
    in.alpha = alpha > kPi / 2 ? kPi - alpha : alpha;
    const Eigen::Vector3d across = g.chord - g.chord.dot(v_hat) * v_hat;  // chord's part normal to the flow
    if (across.norm() > 1e-12) in.lift_direction = (cos_a >= 0 ? 1.0 : -1.0) * across.normalized();
    in.valid = true;
    return in;
  };

  WingLoads loads;
  double weight = 0;
  const double dr = wing.length_m / options.strips;
  for (int i = 0; i < options.strips; ++i) {
    const double r = (i + 0.5) * dr;
    const double c = wing.mean_chord_m * wing.planform.ChordOverMean(r / wing.length_m);
    if (c <= 0) continue;
    StripGeometry g[5];
    for (int k = 0; k < 5; ++k) g[k] = Strip(wing, poses[k], r, side);
    auto velocity = [&](int k) {  // k = 1, 2, 3
      return Eigen::Vector3d((g[k + 1].point - g[k - 1].point) / (2 * h) + rigid_velocity(g[k].point));
    };
    const StripGeometry& g1 = g[2];
    const Eigen::Vector3d v = velocity(2);
    const Incidence in = incidence(g1, v);
    Eigen::Vector3d force_axis = Eigen::Vector3d::Zero();  // acting on the feathering axis
    if (in.valid) {
      const double speed = in.v_perp.norm();
      const Eigen::Vector3d drag_direction = -in.v_perp / speed;
      if (options.translational) {
        const double alpha_deg = in.alpha / kRadPerDeg;
        force_axis += 0.5 * rho * speed * speed * c * dr *
                      (LiftCoefficientDickinson1999(alpha_deg) * in.lift_direction +
                       DragCoefficientDickinson1999(alpha_deg) * drag_direction);
      }
      if (options.rotational) {
        // Sane & Dickinson's ω is the plate's rotation about its span axis; the circulation it
        // sheds, Γ = C_rot ω c², gives the Kutta–Joukowski force ρ Γ (ω̂ × v⊥): magnitude
        // C_rot ρ ω U c², raising lift when the leading edge pitches up into the motion, and
        // continuous through stroke reversal (no side to choose).
        const Eigen::Vector3d chord_rate = (g[3].chord - g[1].chord) / (2 * h);
        const Eigen::Vector3d spin = g1.chord.cross(chord_rate).dot(g1.span) * g1.span;  // ω along the span
        force_axis += c_rot * rho * c * c * dr * spin.cross(in.v_perp);
      }
    }
    Eigen::Vector3d force_mid = Eigen::Vector3d::Zero();  // acting on the mid-chord
    const double to_mid = (0.5 - wing.feathering_axis_chords) * c;
    const Eigen::Vector3d mid1 = g1.point - to_mid * g1.chord;
    if (options.added_mass) {
      // a_n is the rate of change of the plate's normal velocity (Sane & Dickinson's φ̈ and α̈
      // terms), not the normal part of the acceleration: a plate revolving steadily at fixed α
      // has centripetal acceleration but no added-mass force.
      auto normal_velocity = [&](int k) {
        const Eigen::Vector3d mid_before = g[k - 1].point - to_mid * g[k - 1].chord;
        const Eigen::Vector3d mid_after = g[k + 1].point - to_mid * g[k + 1].chord;
        const Eigen::Vector3d mid = g[k].point - to_mid * g[k].chord;
        const Eigen::Vector3d v_mid = (mid_after - mid_before) / (2 * h) + rigid_velocity(mid);
        return v_mid.dot(g[k].span.cross(g[k].chord).normalized());
      };
      const double normal_acceleration = (normal_velocity(3) - normal_velocity(1)) / (2 * h);
      force_mid = -rho * kPi / 4 * c * c * dr * normal_acceleration * g1.span.cross(g1.chord).normalized();
    }
    loads.force_N += force_axis + force_mid;
    loads.moment_Nm += g1.point.cross(force_axis) + mid1.cross(force_mid);
    const double w_axis = force_axis.norm(), w_mid = force_mid.norm();
    loads.center_of_pressure_m += w_axis * g1.point + w_mid * mid1;
    weight += w_axis + w_mid;
  }
  if (weight > 0) loads.center_of_pressure_m /= weight;
  return loads;
}

WingLoads PairLoadsAt(const MothModel& model, double t, const BodyMotion& motion, const QuasiSteadyOptions& options) {
  const PoseFunction pose = ModelPose(model);
  const WingLoads left = WingLoadsAt(model, pose, t, motion, +1, options);
  const WingLoads right = WingLoadsAt(model, pose, t, motion, -1, options);
  WingLoads pair;
  pair.force_N = left.force_N + right.force_N;
  pair.moment_Nm = left.moment_Nm + right.moment_Nm;
  const double wl = left.force_N.norm(), wr = right.force_N.norm();
  if (wl + wr > 0) pair.center_of_pressure_m = (wl * left.center_of_pressure_m + wr * right.center_of_pressure_m) / (wl + wr);
  return pair;
}

WingLoads CycleMeanLoads(const MothModel& model, const BodyMotion& motion, int samples,
                         const QuasiSteadyOptions& options) {
  WingLoads mean;
  for (int k = 0; k < samples; ++k) {
    const WingLoads loads = PairLoadsAt(model, model.period_s * k / samples, motion, options);
    mean.force_N += loads.force_N / samples;
    mean.moment_Nm += loads.moment_Nm / samples;
    mean.center_of_pressure_m += loads.center_of_pressure_m / samples;
  }
  return mean;
}

}  // namespace hoverlab
