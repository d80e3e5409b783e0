#include "calib/image_origin.h"

#include <gtest/gtest.h>

#include "calib/pinhole.h"
#include "calib/reconstruction.h"
#include "core/input_error.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(ImageOriginTest, FlipIsItsOwnInverse) {
  const auto rig = testing::MakeRig(2, 51);
  const DltCamera twice = FlipDltVertically(FlipDltVertically(rig.cameras[0], 1024), 1024);
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(twice.L[k], rig.cameras[0].L[k], 1e-9 * (1 + std::abs(rig.cameras[0].L[k])));
  EXPECT_DOUBLE_EQ(FlipVVertically(1.0, 1024), 1024.0);  // top-left pixel centre ↔ bottom-left one
}

TEST(ImageOriginTest, FlippedCoefficientsProjectToFlippedPoints) {
  const auto rig = testing::MakeRig(1, 52);
  const Eigen::Vector3d x(0.02, 0.01, -0.03);
  const Eigen::Vector2d top_left = rig.cameras[0].Project(x);
  const Eigen::Vector2d lower_left = FlipDltVertically(rig.cameras[0], 800).Project(x);
  EXPECT_NEAR(lower_left.x(), top_left.x(), 1e-9);
  EXPECT_NEAR(lower_left.y(), 801.0 - top_left.y(), 1e-9);
}

TEST(ImageOriginTest, ReconstructionIsTheSameInBothOrigins) {
  const auto rig = testing::MakeRig(3, 53);
  std::mt19937 rng(1);
  PointTracks2d tracks;
  tracks.point_names = {"pt1", "pt2"};
  tracks.num_cameras = 3;
  tracks.Resize(4);
  for (int f = 0; f < 4; ++f)
    for (int p = 0; p < 2; ++p) {
      const Eigen::Vector3d x = testing::RandomPoints(1, 0.05, rng)[0];
      for (int c = 0; c < 3; ++c) tracks.at(f, p, c) = testing::AddNoise(rig.cameras[c].Project(x), 0.5, rng);
    }
  PointTracks2d flipped = tracks;
  FlipTracksVertically(&flipped, -1, 1024);
  std::vector<DltCamera> flipped_cameras;
  for (const auto& camera : rig.cameras) flipped_cameras.push_back(FlipDltVertically(camera, 1024));
  const PointTracks3d a = Reconstruct(rig.cameras, tracks), b = Reconstruct(flipped_cameras, flipped);
  for (std::size_t i = 0; i < a.x_in_lab.size(); ++i) {
    EXPECT_NEAR((a.x_in_lab[i] - b.x_in_lab[i]).norm(), 0.0, 1e-12);
    EXPECT_NEAR(a.residual_px[i], b.residual_px[i], 1e-9);
  }
}

TEST(ImageOriginTest, LowerLeftCameraIsOnlyRightAfterTheFlip) {
  const auto rig = testing::MakeRig(1, 54);
  const DltCamera lower_left = FlipDltVertically(rig.cameras[0], 1024);
  const PinholeCamera back = PinholeFromDlt(FlipDltVertically(lower_left, 1024));
  EXPECT_NEAR((back.cam_from_lab - rig.pinholes[0].cam_from_lab).norm(), 0.0, 1e-9);
  // Read as if it were top-left, a lower-left calibration describes a mirrored camera.
  EXPECT_GT((PinholeFromDlt(lower_left).cam_from_lab - rig.pinholes[0].cam_from_lab).norm(), 0.1);
}

TEST(ImageOriginTest, ParsesNames) {
  EXPECT_EQ(ParseImageOrigin("lower-left", "origin"), ImageOrigin::kLowerLeft);
  EXPECT_THROW(ParseImageOrigin("bottom", "origin"), InputError);
}

}  // namespace
}  // namespace hoverlab
