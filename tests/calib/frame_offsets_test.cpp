#include "calib/frame_offsets.h"

#include <gtest/gtest.h>

#include "calib/reconstruction.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

// A point moving along a straight line at constant speed: linear interpolation is then exact.
Eigen::Vector3d Trajectory(double frame) { return {0.01 + 0.002 * frame, -0.02 + 0.001 * frame, 0.0015 * frame}; }

TEST(FrameOffsetsTest, SubframeOffsetsReconstructAMovingPointExactly) {
  const auto rig = testing::MakeRig(3, 41);
  const double s[3] = {0.0, 0.25, 0.6};
  PointTracks2d tracks;
  tracks.point_names = {"pt1"};
  tracks.num_cameras = 3;
  tracks.Resize(12);
  // Camera c's row k sampled the point at reference time k − s_c, so its own track evaluated at
  // row position k + s_c is the point at reference time k.
  for (int f = 0; f < 12; ++f)
    for (int c = 0; c < 3; ++c) tracks.at(f, 0, c) = rig.cameras[c].Project(Trajectory(f - s[c]));
  std::vector<std::vector<double>> offsets(12, {0.0, 3.25, -1.4});  // −1.4 has fractional part 0.6
  ReconstructionOptions options;
  options.frame_offsets = offsets;
  const PointTracks3d xyz = Reconstruct(rig.cameras, tracks, options);
  for (int f = 0; f < 12; ++f) {
    // Perspective bends the image of a straight 3D path, so linear interpolation is not exact:
    // at 2.7 mm per frame and 0.6 m it leaves a few micrometres, against the ~0.5 mm error of
    // ignoring the offsets (checked below).
    EXPECT_NEAR((xyz.x_in_lab[xyz.index(f, 0)] - Trajectory(f)).norm(), 0.0, 1e-5) << "frame " << f;
  }
  const PointTracks3d ignored = Reconstruct(rig.cameras, tracks);
  EXPECT_GT((ignored.x_in_lab[ignored.index(5, 0)] - Trajectory(5)).norm(), 2e-4);
}

TEST(FrameOffsetsTest, FollowsDltdvRulesAtGapsAndEnds) {
  PointTracks2d tracks;
  tracks.point_names = {"a"};
  tracks.num_cameras = 1;
  tracks.Resize(5);
  for (int f = 0; f < 5; ++f) tracks.at(f, 0, 0) = Eigen::Vector2d(10.0 * f, 100.0);
  tracks.at(2, 0, 0) = Eigen::Vector2d(NAN, NAN);
  const PointTracks2d shifted = ApplySubframeOffsets(tracks, std::vector<std::vector<double>>(5, {0.5}));
  EXPECT_DOUBLE_EQ(shifted.at(0, 0, 0).x(), 5.0);                // interpolated with row 1
  EXPECT_DOUBLE_EQ(shifted.at(1, 0, 0).x(), 15.0);               // row 2 missing: extrapolate from row 0
  EXPECT_TRUE(std::isnan(shifted.at(2, 0, 0).x()));              // missing stays missing
  EXPECT_DOUBLE_EQ(shifted.at(3, 0, 0).x(), 35.0);               // with row 4
  EXPECT_DOUBLE_EQ(shifted.at(4, 0, 0).x(), 45.0);               // last row: extrapolate from row 3
  const PointTracks2d integer = ApplySubframeOffsets(tracks, std::vector<std::vector<double>>(5, {-2.0}));
  EXPECT_DOUBLE_EQ(integer.at(3, 0, 0).x(), 30.0);               // integer offsets change nothing
}

}  // namespace
}  // namespace hoverlab
