// The animal (DESIGN.md §2, sim/model): one description of the moth that the reduced flight model,
// the quasi-steady aerodynamics, the renderer and the CFD all stand on. Loaded from
// data/moth/manduca.json (see its PROVENANCE.md); constant once loaded (the MuJoCo mjModel habit):
// simulations keep their changing state elsewhere.
//
// Frames. Body frame: origin at the wing hinge (the midpoint of the two wing roots), x_b along the
// body axis towards the head (abdomen tip → head), y_b to the left, z_b dorsal. Stroke-plane frame:
// origin at the hinge, x_s the stroke direction (anterior, in the stroke plane and the sagittal
// plane), y_s to the left (the span axis at φ = 0 for the left wing), z_s the stroke-plane normal
// (dorsal side). Both are pitched in the lab: θ_b (body pitch) and θ_w (stroke-plane angle β),
// positive nose-up, rotating x towards z.
//
// Wing kinematics relative to the stroke-plane frame, for the left wing (the right one mirrors it):
//   positional angle φ(t): the span's angle from y_s towards x_s (forward positive);
//   elevation ψ(t): the span's angle out of the stroke plane (towards z_s positive);
//   feathering θ_f(t): the chord's rotation about the span from x_s, leading edge up positive, so
//   that the geometric angle of attack is θ_f in a downstroke (wing moving +x_s) and 180° − θ_f in
//   an upstroke; θ_f = 90° is a vertical wing at reversal.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/fourier.h"

namespace hoverlab {

struct EllipsoidSegment {
  std::string name;
  Eigen::Vector2d center_in_body_m = Eigen::Vector2d::Zero();  // (x_b, z_b) relative to the hinge
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();      // along x_b, y_b, z_b
};

struct WingPlanform {
  std::vector<double> r_over_R;        // 0 … 1, increasing
  std::vector<double> chord_over_mean;  // c(r)/c̄, same length
  // c(r)/c̄ by linear interpolation; 0 outside [0, 1].
  double ChordOverMean(double r_over_R_value) const;
};

struct WingDescription {
  double length_m = 0;       // L: hinge to tip, the study's single-wing span
  double mean_chord_m = 0;   // c̄ = area / L
  double mass_kg = 0;        // one wing
  double root_offset_m = 0;  // lateral distance of each wing root from the body midline
  double feathering_axis_chords = 0.25;  // x̂₀: span axis behind the leading edge, in chords
  double thickness_m = 0;                // mesh only (a thin plate)
  WingPlanform planform;
  // The wing pair's pitch inertia about its centre of mass as the hinge feels it (I_w of MODEL.md,
  // one of its two least-known parameters), when the file gives it ("pair_pitch_inertia_kg_m2");
  // 0: the thin plates' own, from mass and planform (mass_properties.h).
  double pair_pitch_inertia_kg_m2 = 0;
};

struct WingKinematics {
  FourierSeries positional;  // φ(t), radians
  FourierSeries elevation;   // ψ(t)
  FourierSeries feathering;  // θ_f(t)
};

struct MothModel {
  std::string name;
  std::string path;  // where it was loaded from, for messages
  double gravity_m_s2 = 9.81;
  double air_density_kg_m3 = 1.225;
  double air_kinematic_viscosity_m2_s = 1.5e-5;
  double period_s = 0.04;
  double total_mass_kg = 0;
  double body_pitch_rad = 0;    // θ_b0, the hover posture
  double stroke_plane_rad = 0;  // θ_w0 = β0 in the lab at hover
  std::vector<EllipsoidSegment> body_segments;
  WingDescription wing;
  WingKinematics kinematics;
  // The kinematic parameters that trim adjusts, by name: "positional.mean", "positional.cos1",
  // "feathering.mean", … (series.mean, series.cosN, series.sinN).
  std::vector<std::string> trim_parameters;

  double wing_pair_mass_kg() const { return 2 * wing.mass_kg; }
  double body_mass_kg() const { return total_mass_kg - wing_pair_mass_kg(); }
  // A named Fourier coefficient (see trim_parameters), radians; throws InputError for a bad name.
  double& Parameter(const std::string& parameter);
  double Parameter(const std::string& parameter) const;
  void Check() const;  // throws InputError naming the key
};

// Strict: unknown keys are refused with their path ("wing.planform.chord"), as are missing ones
// and values out of range. Angles in the file are degrees (keys end in _deg).
MothModel LoadMothModel(const std::string& path);
// Writes MODEL in the same format (the trimmed model of `hoverlab trim`).
std::string MothModelToJson(const MothModel& model);

}  // namespace hoverlab
