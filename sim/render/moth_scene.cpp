#include "sim/render/moth_scene.h"

#include <Eigen/Geometry>
#include <cmath>

#include "sim/model/body_shape.h"
#include "sim/model/mass_properties.h"
#include "sim/model/moth_meshes.h"

namespace hoverlab {
namespace {

// lab_from_wing for the left wing: the wing mesh's x (towards the leading edge) → chord, y →
// span, z → chord × span, in the stroke-plane frame; then the stroke plane into the lab.
Eigen::Matrix3d LeftWingRotation(const MothModel& model, const MothPose& pose) {
  const double T = model.period_s, t = pose.time_s;
  const WingAxes axes = LeftWingAxes(model.kinematics.positional.Value(t, T), model.kinematics.elevation.Value(t, T),
                                     model.kinematics.feathering.Value(t, T));
  Eigen::Matrix3d stroke_from_wing;
  stroke_from_wing.col(0) = axes.chord;
  stroke_from_wing.col(1) = axes.span;
  stroke_from_wing.col(2) = axes.chord.cross(axes.span);
  return PitchRotation(pose.stroke_plane_rad) * stroke_from_wing;
}

const Eigen::Matrix3d kMirrorY = Eigen::Vector3d(1, -1, 1).asDiagonal();

}  // namespace

MothMeshes MakeMothMeshes(const MothModel& model) { return {BodyMesh(model), WingMesh(model)}; }

Eigen::Matrix3d PitchRotation(double theta) {
  Eigen::Matrix3d r;
  r << std::cos(theta), 0, -std::sin(theta),  //
      0, 1, 0,                                 //
      std::sin(theta), 0, std::cos(theta);
  return r;
}

Scene BuildMothScene(const MothModel& model, const MothMeshes& meshes, const MothPose& pose) {
  Scene scene;
  scene.objects.push_back({&meshes.body, PitchRotation(pose.body_pitch_rad), pose.hinge_in_lab, 0.75f});
  const Eigen::Matrix3d left = LeftWingRotation(model, pose);
  const Eigen::Matrix3d stroke_to_lab = PitchRotation(pose.stroke_plane_rad);
  const Eigen::Vector3d root(0, model.wing.root_offset_m, 0);
  scene.objects.push_back({&meshes.wing, left, pose.hinge_in_lab + stroke_to_lab * root, 0.9f});
  // The right wing is the left one mirrored in the sagittal plane (y_s → −y_s).
  scene.objects.push_back(
      {&meshes.wing, stroke_to_lab * kMirrorY * stroke_to_lab.transpose() * left, pose.hinge_in_lab + stroke_to_lab * kMirrorY * root, 0.9f});
  return scene;
}

MothPoints ComputeMothPoints(const MothModel& model, const MothPose& pose) {
  const Eigen::Matrix3d body_to_lab = PitchRotation(pose.body_pitch_rad);
  auto body_point = [&](double x, double z) { return Eigen::Vector3d(pose.hinge_in_lab + body_to_lab * Eigen::Vector3d(x, 0, z)); };
  MothPoints points;
  const auto [tail, nose] = BodyExtent(model);
  points.head = body_point(nose, BodySectionAt(model, nose - 1e-9).value_or(BodySection{}).center_z_m);
  for (const auto& s : model.body_segments) {
    if (s.name == "head") points.head = body_point(s.center_in_body_m.x(), s.center_in_body_m.y());
  }
  points.abdomen_tip = body_point(tail, BodySectionAt(model, tail + 1e-9).value_or(BodySection{}).center_z_m);
  const Eigen::Matrix3d stroke_to_lab = PitchRotation(pose.stroke_plane_rad);
  const double T = model.period_s, t = pose.time_s;
  const WingAxes axes = LeftWingAxes(model.kinematics.positional.Value(t, T), model.kinematics.elevation.Value(t, T),
                                     model.kinematics.feathering.Value(t, T));
  const Eigen::Vector3d tip_left = Eigen::Vector3d(0, model.wing.root_offset_m, 0) + model.wing.length_m * axes.span;
  points.wingtip_left = pose.hinge_in_lab + stroke_to_lab * tip_left;
  points.wingtip_right = pose.hinge_in_lab + stroke_to_lab * (kMirrorY * tip_left);
  return points;
}

std::vector<Eigen::Vector3d> LabVertices(const SceneObject& object) {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(object.mesh->vertices.size());
  for (const auto& v : object.mesh->vertices) vertices.push_back(object.lab_from_mesh * v + object.translation_m);
  return vertices;
}

}  // namespace hoverlab
