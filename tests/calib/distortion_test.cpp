#include "calib/distortion.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

CameraProfile TypicalProfile() {
  // A wide high-speed lens: barrel distortion of several pixels at the corners.
  CameraProfile p;
  p.camera_number = 1;
  p.f_px = 900;
  p.width_px = 1024;
  p.height_px = 1024;
  p.cx_px = 515.3;
  p.cy_px = 508.9;
  p.k1 = -0.21;
  p.k2 = 0.09;
  p.t1 = 0.0012;
  p.t2 = -0.0007;
  p.k3 = -0.01;
  return p;
}

TEST(DistortionTest, MatchesOpenCvModelByHand) {
  const CameraProfile p = TypicalProfile();
  const Eigen::Vector2d uv(800.0, 200.0);
  const double x = (800.0 - p.cx_px) / p.f_px, y = (200.0 - p.cy_px) / p.f_px, r2 = x * x + y * y;
  const double radial = 1 + p.k1 * r2 + p.k2 * r2 * r2 + p.k3 * r2 * r2 * r2;
  const double xd = x * radial + 2 * p.t1 * x * y + p.t2 * (r2 + 2 * x * x);
  const double yd = y * radial + p.t1 * (r2 + 2 * y * y) + 2 * p.t2 * x * y;
  const Eigen::Vector2d d = p.Distort(uv);
  EXPECT_NEAR(d.x(), xd * p.f_px + p.cx_px, 1e-10);
  EXPECT_NEAR(d.y(), yd * p.f_px + p.cy_px, 1e-10);
}

TEST(DistortionTest, UndistortInvertsDistortAcrossTheImage) {
  const CameraProfile p = TypicalProfile();
  double worst = 0, largest_shift = 0;
  for (double u = 1; u <= 1024; u += 31) {
    for (double v = 1; v <= 1024; v += 29) {
      const Eigen::Vector2d uv(u, v);
      const Eigen::Vector2d distorted = p.Distort(uv);
      worst = std::max(worst, (p.Undistort(distorted) - uv).norm());
      largest_shift = std::max(largest_shift, (distorted - uv).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(largest_shift, 10.0);  // the test lens really distorts
}

TEST(DistortionTest, NanStaysNan) {
  EXPECT_TRUE(TypicalProfile().Undistort(Eigen::Vector2d(NAN, 3)).array().isNaN().any());
}

TEST(DistortionTest, ReadsEasyWandProfileAndRoundTrips) {
  testing::TempDir dir;
  const std::string path =
      dir.Write("profile.txt", "2 1000 640 480 320.5 240.5 1 -0.1 0.01 0 0 0\n1 900 640 480 321 241 1 0 0 0 0 0\n");
  const auto profiles = ReadCameraProfiles(path, 2);
  ASSERT_EQ(profiles.size(), 2u);
  EXPECT_EQ(profiles[0].camera_number, 1);  // sorted by camera number
  EXPECT_EQ(profiles[1].k1, -0.1);
  std::ostringstream out;
  WriteCameraProfiles(out, profiles);
  const auto back = ReadCameraProfiles(dir.Write("back.txt", out.str()), 2);
  EXPECT_EQ(back[1].cx_px, 320.5);
}

TEST(DistortionTest, BadProfilesNameTheLine) {
  testing::TempDir dir;
  try {
    ReadCameraProfiles(dir.Write("p.txt", "1 1000 640 480 320 240 1 0 0 0 0 0\n2 1000 640 480 320 240 1 0 0\n"), 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.txt:2: expected 12 columns"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadCameraProfiles(dir.Write("q.txt", "1 1000 640 480 320 240 1 0 0 0 0 0\n"), 2), InputError);
  EXPECT_THROW(ReadCameraProfiles(dir.Write("r.txt", "1 -5 640 480 320 240 1 0 0 0 0 0\n"), 1), InputError);
}

}  // namespace
}  // namespace hoverlab
