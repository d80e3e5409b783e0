#include "calib/residual_summary.h"

#include <gtest/gtest.h>

#include "calib/reconstruction.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(ResidualSummaryTest, DescribeUsesInterpolatedQuantilesAndSkipsNan) {
  std::vector<double> values;
  for (int i = 0; i <= 100; ++i) values.push_back(i);
  values.push_back(NAN);
  const DistributionStats stats = Describe(values);
  EXPECT_EQ(stats.count, 101);
  EXPECT_DOUBLE_EQ(stats.median, 50.0);
  EXPECT_DOUBLE_EQ(stats.p95, 95.0);
  EXPECT_DOUBLE_EQ(stats.max, 100.0);
  EXPECT_TRUE(std::isnan(Describe({NAN}).median));
}

TEST(ResidualSummaryTest, SinglesOutTheCameraWithABadCalibration) {
  const auto rig = testing::MakeRig(6, 81);
  auto wrong = rig.cameras;
  wrong[2].L[3] += 8.0;  // camera 3's coefficients put everything 8 px off along u
  std::mt19937 rng(1);
  PointTracks2d tracks;
  tracks.point_names = {"pt1"};
  tracks.num_cameras = 6;
  tracks.Resize(200);
  const auto truth = testing::RandomPoints(200, 0.08, rng);
  for (int f = 0; f < 200; ++f)
    for (int c = 0; c < 6; ++c) tracks.at(f, 0, c) = testing::AddNoise(rig.cameras[c].Project(truth[f]), 0.3, rng);
  const PointTracks3d xyz = Reconstruct(wrong, tracks);
  const ReconstructionSummary summary = SummarizeReconstruction(wrong, tracks, xyz);
  ASSERT_EQ(summary.cameras.size(), 6u);
  EXPECT_EQ(summary.points[0].frames_reconstructed, 200);
  EXPECT_DOUBLE_EQ(summary.points[0].mean_cameras_used, 6.0);
  for (int c = 0; c < 6; ++c) {
    if (c == 2) continue;
    EXPECT_GT(summary.cameras[2].reprojection_error_px.median, 2 * summary.cameras[c].reprojection_error_px.median);
  }
}

}  // namespace
}  // namespace hoverlab
