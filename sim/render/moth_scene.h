// The scene of one instant (pure code: no OpenGL, testable on its own; the Basilisk/MuJoCo habit
// of building the scene apart from the backend). The moth's body mesh is placed by its pose, each
// wing mesh by the wing kinematics at that time relative to the stroke plane, and the stroke
// plane by its own pitch, all in the lab frame of DESIGN.md §3 (X forward, Y left, Z up; pitch
// rotates X towards Z).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/model/mesh.h"
#include "sim/model/moth_model.h"

namespace hoverlab {

struct MothPose {
  Eigen::Vector3d hinge_in_lab = Eigen::Vector3d::Zero();
  double body_pitch_rad = 0;    // θ_b
  double stroke_plane_rad = 0;  // θ_w (β)
  double time_s = 0;            // the wing kinematics' phase
};

struct SceneObject {
  const TriangleMesh* mesh = nullptr;
  Eigen::Matrix3d lab_from_mesh = Eigen::Matrix3d::Identity();  // may be a reflection (right wing)
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  float grey = 0.8f;  // reflectance
};

struct Scene {
  std::vector<SceneObject> objects;
  std::vector<std::vector<Eigen::Vector3d>> polylines;  // trails, drawn as lines
};

struct MothMeshes {
  TriangleMesh body, wing;  // body.obj, wing.obj (left)
};
MothMeshes MakeMothMeshes(const MothModel& model);

// The planar pitch rotation in 3D: X towards Z by THETA (a rotation about −Y).
Eigen::Matrix3d PitchRotation(double theta_rad);

Scene BuildMothScene(const MothModel& model, const MothMeshes& meshes, const MothPose& pose);

// The four points the study digitized, in the lab: head centre (the centre of the segment named
// "head", else the nose), abdomen tip (the tail end of the body), and the two wingtips.
struct MothPoints {
  Eigen::Vector3d head, abdomen_tip, wingtip_left, wingtip_right;
};
MothPoints ComputeMothPoints(const MothModel& model, const MothPose& pose);

// Every vertex of OBJECT in the lab.
std::vector<Eigen::Vector3d> LabVertices(const SceneObject& object);

}  // namespace hoverlab
