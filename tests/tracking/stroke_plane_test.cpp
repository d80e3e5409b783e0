#include "tracking/stroke_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"

namespace hoverlab {
namespace {


TEST(StrokePlaneTest, OrientedAnteriorlyPositiveWhenTheFrontIsHigher) {
  // A downstroke from behind-and-up... to front: front end 20° up.
  const Eigen::Vector3d back(-std::cos(20 * kRadPerDeg), 0.04, -std::sin(20 * kRadPerDeg));
  const Eigen::Vector3d front(std::cos(20 * kRadPerDeg), 0.04, std::sin(20 * kRadPerDeg));
  EXPECT_NEAR(StrokePlaneAngle(back, front), 20 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(StrokePlaneAngle(front, back), 20 * kRadPerDeg, 1e-12);  // the upstroke gives the same plane
  EXPECT_NEAR(StrokePlaneAngle(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1)), 0.0, 1e-12);
}

MeanHalfStroke At(double mid, double beta) {
  MeanHalfStroke h;
  h.mid_s = mid;
  h.start_s = mid - 0.01;
  h.end_s = mid + 0.01;
  h.stroke_plane_rad = beta;
  return h;
}

TEST(StrokePlaneTest, SplineInterpolatesAndDoesNotExtrapolate) {
  std::vector<MeanHalfStroke> halves;
  for (int i = 0; i < 10; ++i) halves.push_back(At(0.02 * i + 0.01, 0.3 + 0.5 * (0.02 * i + 0.01)));  // linear in t
  const StrokePlaneSpline spline(halves);
  EXPECT_NEAR(spline(0.01), 0.305, 1e-12);  // passes through its knots
  EXPECT_NEAR(spline(0.1), 0.35, 1e-4);     // a natural spline is exact for a line
  EXPECT_TRUE(std::isnan(spline(0.0)));
  EXPECT_TRUE(std::isnan(spline(0.5)));
  EXPECT_TRUE(StrokePlaneSpline({At(0.1, 0.2)}).empty());
}

TEST(StrokePlaneTest, AveragesPairedWingsAndKeepsUnpairedOnes) {
  HalfStroke l, r, lonely;
  l.wing = Wing::kLeft;
  r.wing = Wing::kRight;
  l.start.time_s = 0.000;
  l.end.time_s = 0.020;
  r.start.time_s = 0.001;
  r.end.time_s = 0.021;
  l.start.tip_in_calib = Eigen::Vector3d(-1, 1, -0.2);
  l.end.tip_in_calib = Eigen::Vector3d(1, 1, 0.2);
  r.start.tip_in_calib = Eigen::Vector3d(-1, -1, -0.3);
  r.end.tip_in_calib = Eigen::Vector3d(1, -1, 0.3);
  lonely = l;
  lonely.kind = StrokeKind::kUpstroke;
  lonely.start.time_s = 0.020;
  lonely.end.time_s = 0.040;
  const auto mean = AverageWings({l, lonely}, {r}, Eigen::Matrix3d::Identity(), 0.04);
  ASSERT_EQ(mean.size(), 2u);
  EXPECT_EQ(mean[0].wings, 2);
  EXPECT_NEAR(mean[0].mid_s, 0.0105, 1e-12);
  EXPECT_NEAR(mean[0].stroke_plane_rad, 0.5 * (std::asin(0.4 / std::hypot(2, 0.4)) + std::asin(0.6 / std::hypot(2, 0.6))),
              1e-12);
  EXPECT_EQ(mean[1].wings, 1);
}

}  // namespace
}  // namespace hoverlab
