#include "calib/triangulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

std::vector<Eigen::Vector2d> Observe(const std::vector<DltCamera>& cameras, const Eigen::Vector3d& x, double sigma,
                                     std::mt19937& rng) {
  std::vector<Eigen::Vector2d> uv;
  for (const auto& camera : cameras) uv.push_back(testing::AddNoise(camera.Project(x), sigma, rng));
  return uv;
}

class TriangulationRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(TriangulationRoundTrip, NoiseFreePointsComeBackTo1e9) {
  const auto rig = testing::MakeRig(GetParam(), 31);
  std::mt19937 rng(1);
  for (const auto& x : testing::RandomPoints(200, 0.08, rng)) {
    const auto uv = Observe(rig.cameras, x, 0.0, rng);
    const TriangulatedPoint point = Triangulate(rig.cameras, uv);
    EXPECT_EQ(point.cameras_used, GetParam());
    EXPECT_NEAR((point.x_in_lab - x).norm(), 0.0, 1e-9);
    EXPECT_LT(point.residual_px, 1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(Cameras, TriangulationRoundTrip, ::testing::Values(2, 3, 6, 8));

TEST(TriangulationTest, OneCameraGivesNanNeverZero) {
  const auto rig = testing::MakeRig(3, 32);
  std::mt19937 rng(2);
  auto uv = Observe(rig.cameras, Eigen::Vector3d(0.01, 0.02, 0.0), 0.0, rng);
  uv[0] = uv[2] = Eigen::Vector2d(NAN, NAN);
  const TriangulatedPoint point = Triangulate(rig.cameras, uv);
  EXPECT_EQ(point.cameras_used, 1);
  EXPECT_TRUE(point.x_in_lab.array().isNaN().all());
  EXPECT_TRUE(std::isnan(point.residual_px));
  uv[1] = Eigen::Vector2d(NAN, NAN);
  EXPECT_TRUE(std::isnan(Triangulate(rig.cameras, uv).residual_px));
}

TEST(TriangulationTest, ResidualIsDltdv8Formula) {
  const auto rig = testing::MakeRig(4, 33);
  std::mt19937 rng(3);
  const auto uv = Observe(rig.cameras, Eigen::Vector3d(0.02, -0.01, 0.03), 0.7, rng);
  const TriangulatedPoint point = Triangulate(rig.cameras, uv);
  double sum = 0;
  for (int c = 0; c < 4; ++c) sum += (rig.cameras[c].Project(point.x_in_lab) - uv[c]).squaredNorm();
  EXPECT_NEAR(point.residual_px, std::sqrt(sum / (2 * 4 - 3)), 1e-12);
}

class TriangulationNoise : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(TriangulationNoise, ResidualsAgreeWithTheNoiseStatistically) {
  // Σ(du² + dv²)/(2n − 3) estimates σ² (the 2n coordinates lose 3 degrees of freedom to the point),
  // so over M points its mean is σ² with relative standard error √(2/(2n−3))/√M: 3000 points
  // give 1.6 % for 2 cameras and 0.9 % for 6; allow 6 %, which also covers the algebraic (not
  // reprojection) weighting of the linear solve.
  const auto [num_cameras, refine] = GetParam();
  const auto rig = testing::MakeRig(num_cameras, 34);
  std::mt19937 rng(4);
  const double sigma = 0.5;
  double mean_res2 = 0, mean_err3d = 0;
  const int count = 3000;
  for (const auto& x : testing::RandomPoints(count, 0.08, rng)) {
    const TriangulatedPoint point = Triangulate(rig.cameras, Observe(rig.cameras, x, sigma, rng), {.refine = refine});
    mean_res2 += point.residual_px * point.residual_px / count;
    mean_err3d += (point.x_in_lab - x).norm() / count;
  }
  EXPECT_NEAR(mean_res2 / (sigma * sigma), 1.0, 0.06);
  // 0.5 px at ~0.6 m with f ≈ 1200 px is ~0.25 mm per ray; the point error must be of that order.
  EXPECT_LT(mean_err3d, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(CamerasAndRefinement, TriangulationNoise,
                         ::testing::Combine(::testing::Values(2, 6), ::testing::Bool()));

TEST(TriangulationTest, RefinementLowersTheReprojectionResidual) {
  const auto rig = testing::MakeRig(5, 35);
  std::mt19937 rng(5);
  for (const auto& x : testing::RandomPoints(100, 0.08, rng)) {
    const auto uv = Observe(rig.cameras, x, 1.0, rng);
    const double linear = Triangulate(rig.cameras, uv).residual_px;
    const double refined = Triangulate(rig.cameras, uv, {.refine = true}).residual_px;
    EXPECT_LE(refined, linear + 1e-12);
  }
}

}  // namespace
}  // namespace hoverlab
