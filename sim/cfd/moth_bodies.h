// The moth of sim/model as rigid parts of the CFD (moving_body.h): the body, carried by the body
// frame, and the two wings, carried by the stroke-plane frame and moving relative to it by the
// model's prescribed kinematics (moth_model.h). Frames as in sim/render/moth_scene.cpp:
//   lab_from_body   = (hinge, R(θ_b)),   lab_from_stroke = (hinge, R(θ_w)),   R the pitch rotation;
//   stroke_from_left_wing = (root (0, +y_r, 0), [chord, span, chord × span](t)) (mass_properties.h);
//   the right wing is the left one mirrored in the sagittal plane: its mesh is the left mesh with
//   y → −y (triangles flipped to stay outward), placed by the proper rotation M R_left M and the
//   root M root, M = diag(1, −1, 1), so its points are the mirror images of the left wing's.
// The CFD cannot resolve the real wing (0.3 mm against cells of 1–2 mm), so the wings are plates
// of a thickness the case chooses (at least two cells: each side then has its own ghost layer).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/cfd/rigid_motion.h"
#include "sim/cfd/six_dof_dynamics.h"
#include "sim/model/mesh.h"
#include "sim/model/moth_model.h"

namespace hoverlab::cfd {

enum MothPart : int { kMothBody = 0, kMothLeftWing = 1, kMothRightWing = 2 };

struct MothMeshOptions {
  double wing_thickness_m = 0;
  int body_stations = 40, body_ring = 24, wing_stations = 40;
};

// Body, left wing, right wing, each in its own frame; closed and outward.
std::vector<TriangleMesh> MakeMothParts(const MothModel& model, const MothMeshOptions& options);

// The longitudinal (x–z) placement of the body and the stroke plane, with rates and accelerations.
struct MothPlacement {
  Eigen::Vector3d hinge_m = Eigen::Vector3d::Zero();                  // lab
  Eigen::Vector2d hinge_velocity_m_s = Eigen::Vector2d::Zero();       // (x, z)
  Eigen::Vector2d hinge_acceleration_m_s2 = Eigen::Vector2d::Zero();  // (x, z)
  double body_pitch_rad = 0, body_pitch_rate_rad_s = 0, body_pitch_acceleration_rad_s2 = 0;
  double stroke_plane_rad = 0, stroke_plane_rate_rad_s = 0, stroke_plane_acceleration_rad_s2 = 0;
  // The 6DoF moth: the full motions of the body and stroke-plane frames (lab_from_body,
  // lab_from_stroke, origins at the hinge). When set, MothPartMotions places the parts by them;
  // the fields above then only report the hinge and the pitch angles (DESIGN.md §3).
  std::optional<RigidMotion> body_frame, stroke_frame;
};

// The motion of a frame pitched by θ about y through a moving point (angular velocity −θ̇ ŷ: the
// pitch rotation is a rotation by −θ about y).
RigidMotion PitchedFrameMotion(const Eigen::Vector3d& origin_m, const Eigen::Vector2d& velocity_m_s,
                               const Eigen::Vector2d& acceleration_m_s2, double theta_rad, double rate_rad_s,
                               double acceleration_rad_s2);

// The placement of the longitudinal moth at state Y (two_body_dynamics.h) with derivative DY, the
// hinge at lateral position HINGE_Y.
MothPlacement LongitudinalMothPlacement(const FlightState<double>& y, const FlightState<double>& dy, double hinge_y_m);
// The placement of the 6DoF moth (six_dof_dynamics.h) at state Y with derivative DY: both frames
// set, and the longitudinal fields as their report.
MothPlacement SixDofMothPlacement(const SixDofState& y, const SixDofState& dy);

// One motion per part of MakeMothParts at time T_S.
std::vector<RigidMotion> MothPartMotions(const MothModel& model, const MothPlacement& placement, double time_s);

}  // namespace hoverlab::cfd
