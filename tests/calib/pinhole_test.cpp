#include "calib/pinhole.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/input_error.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(PinholeTest, RecoversEveryParameterIncludingAspectAndSkew) {
  PinholeCamera truth = testing::LookAt({0.4, -0.3, 0.25}, {0.01, 0.0, -0.02}, 1350.0, {500.25, 530.75});
  truth.aspect_ratio = 1.0125;
  truth.skew_px = 2.5;
  const PinholeCamera back = PinholeFromDlt(DltFromPinhole(truth));
  EXPECT_NEAR((back.center_in_lab - truth.center_in_lab).norm(), 0.0, 1e-12);
  EXPECT_NEAR((back.cam_from_lab - truth.cam_from_lab).norm(), 0.0, 1e-12);
  EXPECT_NEAR(back.principal_distance_px, truth.principal_distance_px, 1e-9);
  EXPECT_NEAR(back.aspect_ratio, truth.aspect_ratio, 1e-12);
  EXPECT_NEAR(back.skew_px, truth.skew_px, 1e-9);
  EXPECT_NEAR((back.principal_point_px - truth.principal_point_px).norm(), 0.0, 1e-9);
  EXPECT_NEAR(back.cam_from_lab.determinant(), 1.0, 1e-12);
}

TEST(PinholeTest, DltRoundTripThroughPinholeIsExact) {
  const auto rig = testing::MakeRig(6, 11);
  for (const DltCamera& dlt : rig.cameras) {
    const DltCamera back = DltFromPinhole(PinholeFromDlt(dlt));
    for (int k = 0; k < 11; ++k) EXPECT_NEAR(back.L[k], dlt.L[k], 1e-9 * (1 + std::abs(dlt.L[k])));
  }
}

TEST(PinholeTest, AgreesWithDltdvCameraPositionFormulas) {
  // DLTcameraPosition: X0 solves [L1 L2 L3; L5 L6 L7; L9 L10 L11] X0 = −(L4, L8, 1);
  // D² = 1/(L9² + L10² + L11²); Uo = D² (L1 L9 + L2 L10 + L3 L11); Vo likewise with L5..L7.
  const auto rig = testing::MakeRig(4, 5);
  for (const DltCamera& dlt : rig.cameras) {
    const auto& L = dlt.L;
    Eigen::Matrix3d M;
    M << L[0], L[1], L[2], L[4], L[5], L[6], L[8], L[9], L[10];
    const Eigen::Vector3d X0 = M.lu().solve(-Eigen::Vector3d(L[3], L[7], 1.0));
    const double D2 = 1.0 / (L[8] * L[8] + L[9] * L[9] + L[10] * L[10]);
    const double Uo = D2 * (L[0] * L[8] + L[1] * L[9] + L[2] * L[10]);
    const double Vo = D2 * (L[4] * L[8] + L[5] * L[9] + L[6] * L[10]);
    const PinholeCamera pinhole = PinholeFromDlt(dlt);
    EXPECT_NEAR((pinhole.center_in_lab - X0).norm(), 0.0, 1e-12);
    EXPECT_NEAR(pinhole.principal_point_px.x(), Uo, 1e-9);
    EXPECT_NEAR(pinhole.principal_point_px.y(), Vo, 1e-9);
  }
}

TEST(PinholeTest, OpticalAxisPointsAtTheTarget) {
  const Eigen::Vector3d center(0.5, 0.2, 0.1);
  const PinholeCamera truth = testing::LookAt(center, Eigen::Vector3d::Zero(), 1000, {512, 512});
  const PinholeCamera back = PinholeFromDlt(DltFromPinhole(truth));
  EXPECT_NEAR(back.optical_axis_in_lab().dot(-center.normalized()), 1.0, 1e-12);
  // The target lands on the principal point.
  EXPECT_NEAR((DltFromPinhole(truth).Project(Eigen::Vector3d::Zero()) - Eigen::Vector2d(512, 512)).norm(), 0.0, 1e-9);
}

TEST(PinholeTest, SingularCoefficientsAreRefused) {
  DltCamera degenerate;
  degenerate.L = {1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 0};
  EXPECT_THROW(PinholeFromDlt(degenerate), InputError);
}

}  // namespace
}  // namespace hoverlab
