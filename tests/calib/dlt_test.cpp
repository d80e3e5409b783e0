#include "calib/dlt.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(DltTest, ProjectionMatrixRoundTripAndNormalisation) {
  const auto rig = testing::MakeRig(3, 1);
  for (const DltCamera& camera : rig.cameras) {
    const DltCamera back = DltCamera::FromProjectionMatrix(-3.7 * camera.ProjectionMatrix());
    for (int k = 0; k < 11; ++k) EXPECT_NEAR(back.L[k], camera.L[k], 1e-12 * std::abs(camera.L[k]) + 1e-15);
  }
}

TEST(DltTest, ProjectionAgreesWithProjectionMatrix) {
  const auto rig = testing::MakeRig(2, 2);
  const Eigen::Vector3d x(0.03, -0.02, 0.05);
  const Eigen::Vector3d h = rig.cameras[0].ProjectionMatrix() * x.homogeneous();
  EXPECT_NEAR((rig.cameras[0].Project(x) - h.hnormalized()).norm(), 0.0, 1e-9);
}

TEST(DltTest, JacobiansMatchCentralDifferences) {
  const auto rig = testing::MakeRig(2, 3);
  const DltCamera& camera = rig.cameras[1];
  const Eigen::Vector3d x(0.02, 0.04, -0.01);
  const auto J = camera.JacobianWrtPoint(x);
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    Eigen::Vector3d dx = Eigen::Vector3d::Zero();
    dx[k] = h;
    const Eigen::Vector2d numeric = (camera.Project(x + dx) - camera.Project(x - dx)) / (2 * h);
    // Central differences are exact to O(h²·f'''): ~1e-5 px/m against entries of ~2000 px/m.
    EXPECT_NEAR((J.col(k) - numeric).norm(), 0.0, 1e-4 * J.norm());
  }
  const auto JL = camera.JacobianWrtCoefficients(x);
  for (int k = 0; k < 11; ++k) {
    const double h = 1e-7 * std::max(1.0, std::abs(camera.L[k]));
    DltCamera plus = camera, minus = camera;
    plus.L[k] += h;
    minus.L[k] -= h;
    const Eigen::Vector2d numeric = (plus.Project(x) - minus.Project(x)) / (2 * h);
    EXPECT_NEAR((JL.col(k) - numeric).norm(), 0.0, 1e-6 * (1 + JL.col(k).norm())) << "L" << k + 1;
  }
}

TEST(DltTest, TemplatedProjectionCarriesAutomaticDerivatives) {
  using Jet = ceres::Jet<double, 3>;
  const auto rig = testing::MakeRig(1, 4);
  const DltCamera& camera = rig.cameras[0];
  const Eigen::Vector3d x(0.01, 0.02, 0.03);
  Jet L[11], X[3], uv[2];
  for (int k = 0; k < 11; ++k) L[k] = Jet(camera.L[k]);
  for (int k = 0; k < 3; ++k) X[k] = Jet(x[k], k);
  ProjectDlt(L, X, uv);
  const auto J = camera.JacobianWrtPoint(x);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(uv[0].v[k], J(0, k), 1e-9 * J.norm());
    EXPECT_NEAR(uv[1].v[k], J(1, k), 1e-9 * J.norm());
  }
}

}  // namespace
}  // namespace hoverlab
