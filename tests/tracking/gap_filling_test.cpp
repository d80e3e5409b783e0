#include "tracking/gap_filling.h"

#include <gtest/gtest.h>

namespace hoverlab {
namespace {

TEST(GapFillingTest, CubicThroughFourNeighboursIsExactForACubic) {
  std::vector<Eigen::Vector3d> track;
  auto f = [](double t) { return Eigen::Vector3d(t * t * t - 2 * t, 0.5 * t * t, 3.0); };
  for (int k = 0; k < 12; ++k) track.push_back(f(k));
  for (int k = 5; k < 8; ++k) track[k] = Eigen::Vector3d::Constant(NAN);
  const GapFillResult result = BridgeShortGaps(track, 3);
  EXPECT_EQ(result.gaps_bridged, 1);
  EXPECT_EQ(result.frames_missing, 0);
  for (int k = 5; k < 8; ++k) {
    EXPECT_TRUE(result.bridged[k]);
    EXPECT_NEAR((result.points[k] - f(k)).norm(), 0.0, 1e-9);
  }
  EXPECT_FALSE(result.bridged[4]);
}

TEST(GapFillingTest, LongGapsAndEndsStayMissing) {
  std::vector<Eigen::Vector3d> track(20, Eigen::Vector3d::Ones());
  for (int k = 0; k < 2; ++k) track[k] = Eigen::Vector3d::Constant(NAN);    // leading
  for (int k = 8; k < 15; ++k) track[k] = Eigen::Vector3d::Constant(NAN);   // 7 > 5
  const GapFillResult result = BridgeShortGaps(track, 5);
  EXPECT_EQ(result.gaps_bridged, 0);
  EXPECT_EQ(result.frames_missing, 9);
  EXPECT_FALSE(IsFinite(result.points[10]));
}

TEST(GapFillingTest, LinearWhenOnlyOneNeighbourOnASide) {
  std::vector<Eigen::Vector3d> track = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::Constant(NAN),
                                        Eigen::Vector3d(2, 2, 2)};
  const GapFillResult result = BridgeShortGaps(track, 1);
  EXPECT_NEAR((result.points[1] - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace hoverlab
