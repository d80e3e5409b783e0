#include "tracking/wing_angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab {
namespace {

TEST(WingAnglesTest, AnglesOfKnownTipPositions) {
  const double beta = 0.3;
  const Eigen::Vector3d d(std::cos(beta), 0, std::sin(beta)), n(-std::sin(beta), 0, std::cos(beta));
  const Eigen::Vector3d hinge(0.1, 0.2, 0.3);
  const double phi = 0.7, psi = 0.1;
  const Eigen::Vector3d left = hinge + 0.05 * (std::sin(phi) * std::cos(psi) * d +
                                               std::cos(phi) * std::cos(psi) * Eigen::Vector3d::UnitY() + std::sin(psi) * n);
  const WingAngles a = ComputeWingAngles(left, hinge, beta, +1);
  EXPECT_NEAR(a.positional_rad, phi, 1e-12);
  EXPECT_NEAR(a.elevation_rad, psi, 1e-12);
}

TEST(WingAnglesTest, SphereFitFindsTheHinge) {
  std::vector<Eigen::Vector3d> tip, abdomen, head;
  const Eigen::Vector3d hinge_in_body(0.03, 0.003, 0.002);
  for (int k = 0; k < 200; ++k) {
    const double pitch = 0.6 + 0.1 * std::sin(k * 0.05);
    const Eigen::Vector3d a(0.01 * k / 200.0, 0, 0);
    const Eigen::Vector3d axis(std::cos(pitch), 0, std::sin(pitch));
    abdomen.push_back(a);
    head.push_back(a + 0.04 * axis);
    const Eigen::Matrix3d lab_from_body = BodyFromLab(axis).transpose();
    const double phi = std::cos(k * 0.16), psi = 0.1 * std::sin(k * 0.32);
    const Eigen::Vector3d r(std::sin(phi) * std::cos(psi), std::cos(phi) * std::cos(psi), std::sin(psi));
    tip.push_back(a + lab_from_body * (hinge_in_body + 0.044 * r));
  }
  const HingeFit fit = FitHinge(tip, abdomen, head);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR((fit.hinge_in_body - hinge_in_body).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fit.tip_radius, 0.044, 1e-9);
  EXPECT_LT(fit.rms_misfit, 1e-9);
}

}  // namespace
}  // namespace hoverlab
