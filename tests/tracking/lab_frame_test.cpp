#include "tracking/lab_frame.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "core/input_error.h"

namespace hoverlab {
namespace {

TEST(LabFrameTest, RightHandedWithZUpAndXForward) {
  const Eigen::Matrix3d R = LabFromCalib(Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(1, 0.3, 0.2));
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d(0, -1, 0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // Forward keeps only its horizontal part.
  EXPECT_NEAR((R * Eigen::Vector3d(1, 0, 0.2)).normalized().dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
}

TEST(LabFrameTest, RefusesForwardAlongUp) {
  EXPECT_THROW(LabFromCalib(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 5)), InputError);
  EXPECT_THROW(LabFromCalib(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), InputError);
}

}  // namespace
}  // namespace hoverlab
