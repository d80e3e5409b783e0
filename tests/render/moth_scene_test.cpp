#include "sim/render/moth_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoverlab {
namespace {

const MothModel& Model() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

TEST(MothSceneTest, MeshTipsAreTheDigitizedWingtips) {
  const MothMeshes meshes = MakeMothMeshes(Model());
  for (double t : {0.0, 0.011, 0.027}) {
    const MothPose pose{Eigen::Vector3d(0.01, -0.02, 0.03), 0.6, 0.35, t};
    const Scene scene = BuildMothScene(Model(), meshes, pose);
    ASSERT_EQ(scene.objects.size(), 3u);
    const MothPoints points = ComputeMothPoints(Model(), pose);
    // The wing mesh's tip station is at y = L on the feathering axis (x = 0 between the leading
    // and trailing edge vertices, which sit at ±thickness/2 in z).
    auto tip = [&](const SceneObject& wing) {
      const auto vertices = LabVertices(wing);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t i = vertices.size() - 4; i < vertices.size(); ++i) sum += vertices[i];
      return Eigen::Vector3d(sum / 4);
    };
    // The four tip vertices average to the leading/trailing-edge midpoint, (x̂₀ − ½) c_tip from
    // the axis; c_tip is the thickness (the mesh's minimum chord).
    const double offset = std::abs(0.5 - Model().wing.feathering_axis_chords) * Model().wing.thickness_m;
    EXPECT_NEAR((tip(scene.objects[1]) - points.wingtip_left).norm(), offset, 1e-9);
    EXPECT_NEAR((tip(scene.objects[2]) - points.wingtip_right).norm(), offset, 1e-9);
    // The right wing mirrors the left one in the sagittal plane through the hinge.
    EXPECT_NEAR(points.wingtip_left.y() - pose.hinge_in_lab.y(), -(points.wingtip_right.y() - pose.hinge_in_lab.y()), 1e-12);
    EXPECT_NEAR(points.wingtip_left.x(), points.wingtip_right.x(), 1e-12);
    const Eigen::Vector3d root = pose.hinge_in_lab + PitchRotation(pose.stroke_plane_rad) *
                                                         Eigen::Vector3d(0, Model().wing.root_offset_m, 0);
    EXPECT_NEAR((points.wingtip_left - root).norm(), Model().wing.length_m, 1e-12);
  }
}

TEST(MothSceneTest, BodyPitchIsTheAbdomenToHeadAngle) {
  const MothMeshes meshes = MakeMothMeshes(Model());
  const MothPose pose{Eigen::Vector3d::Zero(), 0.55, 0.3, 0.0};
  const MothPoints p = ComputeMothPoints(Model(), pose);
  const Eigen::Vector3d axis = p.head - p.abdomen_tip;
  // The head centre and the abdomen tip are not on the x_b axis (the segments sit at different
  // heights), so the digitized pitch differs from θ_b by a fixed offset, which we check here.
  const double offset = std::atan2(axis.z(), axis.x()) - pose.body_pitch_rad;
  const MothPoints q = ComputeMothPoints(Model(), MothPose{Eigen::Vector3d::Zero(), 0.1, 0.3, 0.0});
  const Eigen::Vector3d axis_q = q.head - q.abdomen_tip;
  EXPECT_NEAR(std::atan2(axis_q.z(), axis_q.x()) - 0.1, offset, 1e-12);
  EXPECT_LT(std::abs(offset), 0.05);
}

}  // namespace
}  // namespace hoverlab
