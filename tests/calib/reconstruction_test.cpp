#include "calib/reconstruction.h"

#include <gtest/gtest.h>

#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(ReconstructionTest, UndistortsWithTheProfileBeforeTriangulating) {
  const auto rig = testing::MakeRig(4, 71);
  std::vector<CameraProfile> profiles(4);
  for (int c = 0; c < 4; ++c) {
    profiles[c].camera_number = c + 1;
    profiles[c].f_px = rig.pinholes[c].principal_distance_px;
    profiles[c].width_px = profiles[c].height_px = 1024;
    profiles[c].cx_px = rig.pinholes[c].principal_point_px.x();
    profiles[c].cy_px = rig.pinholes[c].principal_point_px.y();
    profiles[c].k1 = -0.35 + 0.02 * c;
    profiles[c].k2 = 0.05;
    profiles[c].t1 = 0.001;
  }
  std::mt19937 rng(1);
  const auto truth = testing::RandomPoints(30, 0.15, rng);
  PointTracks2d tracks;
  tracks.point_names = {"pt1"};
  tracks.num_cameras = 4;
  tracks.Resize(30);
  for (int f = 0; f < 30; ++f)
    for (int c = 0; c < 4; ++c) tracks.at(f, 0, c) = profiles[c].Distort(rig.cameras[c].Project(truth[f]));
  ReconstructionOptions options;
  options.profiles = profiles;
  const PointTracks3d with_profile = Reconstruct(rig.cameras, tracks, options);
  const PointTracks3d without = Reconstruct(rig.cameras, tracks);
  double worst = 0, worst_residual_without = 0;
  for (int f = 0; f < 30; ++f) {
    worst = std::max(worst, (with_profile.x_in_lab[f] - truth[f]).norm());
    worst_residual_without = std::max(worst_residual_without, without.residual_px[f]);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(worst_residual_without, 1.0);  // the distortion is large enough to matter
}

TEST(ReconstructionTest, PointsSeenByOneCameraAreNanInAWholeTrial) {
  const auto rig = testing::MakeRig(2, 72);
  PointTracks2d tracks;
  tracks.point_names = {"a", "b"};
  tracks.num_cameras = 2;
  tracks.Resize(2);
  tracks.at(0, 0, 0) = rig.cameras[0].Project(Eigen::Vector3d::Zero());
  tracks.at(0, 0, 1) = rig.cameras[1].Project(Eigen::Vector3d::Zero());
  tracks.at(1, 1, 1) = rig.cameras[1].Project(Eigen::Vector3d::Zero());
  const PointTracks3d xyz = Reconstruct(rig.cameras, tracks);
  EXPECT_NEAR(xyz.x_in_lab[xyz.index(0, 0)].norm(), 0.0, 1e-9);
  EXPECT_EQ(xyz.cameras_used[xyz.index(1, 1)], 1);
  EXPECT_TRUE(std::isnan(xyz.residual_px[xyz.index(1, 1)]));
  EXPECT_TRUE(std::isnan(xyz.x_in_lab[xyz.index(1, 0)].x()));
}

}  // namespace
}  // namespace hoverlab
