#include "sim/render/gl_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "calib/pinhole.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

TEST(GlCameraTest, GlProjectionIsTheDltProjection) {
  const auto rig = testing::MakeRig(6, 91);
  std::mt19937 rng(1);
  for (const DltCamera& dlt : rig.cameras) {
    const GlCamera gl = GlCameraFromDlt(dlt, 1024, 1024, Eigen::Vector3d::Zero());
    for (const auto& x : testing::RandomPoints(50, 0.1, rng)) {
      EXPECT_NEAR((GlProjectToPixel(gl, x) - dlt.Project(x)).norm(), 0.0, 1e-9);
      // In front of the camera: inside the depth range.
      const Eigen::Vector4d clip = gl.clip_from_lab * x.homogeneous();
      EXPECT_GT(clip.w(), 0);
      EXPECT_LT(std::abs(clip.z() / clip.w()), 1.0);
    }
  }
}

TEST(GlCameraTest, WorksWhenTheLabOriginIsBehindTheCamera) {
  // A DLT is normalised so that p₃·(origin) = 1; a camera looking away from the origin then sees
  // points with p₃·X < 0, and the GL camera must flip P's sign to keep them inside the clip volume.
  const PinholeCamera pinhole = testing::LookAt({0.6, 0.0, 0.05}, {1.2, 0.0, 0.0}, 1000, {512.5, 512.5});
  const DltCamera dlt = DltFromPinhole(pinhole);
  const Eigen::Vector3d seen(1.2, 0.01, -0.02);
  ASSERT_LT(dlt.ProjectionMatrix().row(2).dot(seen.homogeneous()), 0);
  const GlCamera gl = GlCameraFromDlt(dlt, 1024, 1024, Eigen::Vector3d(1.2, 0, 0));
  const Eigen::Vector4d clip = gl.clip_from_lab * seen.homogeneous();
  EXPECT_GT(clip.w(), 0);
  EXPECT_LT(std::abs(clip.z() / clip.w()), 1.0);
  EXPECT_NEAR((GlProjectToPixel(gl, seen) - dlt.Project(seen)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace hoverlab
