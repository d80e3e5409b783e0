#include "calib/calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

std::vector<Eigen::Vector2d> ProjectAll(const DltCamera& camera, const std::vector<Eigen::Vector3d>& object,
                                        double sigma_px, std::mt19937& rng) {
  std::vector<Eigen::Vector2d> image;
  for (const auto& x : object) image.push_back(testing::AddNoise(camera.Project(x), sigma_px, rng));
  return image;
}

TEST(CalibrationTest, NoiseFreeRoundTripRecoversCoefficients) {
  const auto rig = testing::MakeRig(4, 21);
  const auto object = testing::MakeCalibrationObject();
  std::mt19937 rng(1);
  for (const DltCamera& truth : rig.cameras) {
    const CalibrationResult result = CalibrateCamera(object, ProjectAll(truth, object, 0.0, rng));
    for (int k = 0; k < 11; ++k) EXPECT_NEAR(result.camera.L[k], truth.L[k], 1e-9 * (1 + std::abs(truth.L[k])));
    EXPECT_LT(result.rms_per_coordinate_px, 1e-9);
    EXPECT_EQ(result.points_used, 48);
  }
}

TEST(CalibrationTest, ReportedErrorIsDltdvsRmsPerCoordinate) {
  const auto rig = testing::MakeRig(1, 22);
  const auto object = testing::MakeCalibrationObject();
  std::mt19937 rng(2);
  const auto image = ProjectAll(rig.cameras[0], object, 0.5, rng);
  const CalibrationResult result = CalibrateCamera(object, image);
  double sum = 0;
  for (std::size_t i = 0; i < object.size(); ++i) sum += (result.camera.Project(object[i]) - image[i]).squaredNorm();
  EXPECT_NEAR(result.rms_per_coordinate_px, std::sqrt(sum / (2.0 * static_cast<double>(object.size()))), 1e-12);
}

TEST(CalibrationTest, NoisyErrorsAgreeWithTheNoiseStatistically) {
  // Fitting 11 parameters to 2N coordinates leaves 2N − 11 degrees of freedom, so the mean of
  // rms² over many calibrations is σ² (2N − 11)/(2N). 400 calibrations of 96 coordinates: the
  // relative standard error of the mean is √(2/85)/√400 ≈ 0.8 %; allow 4 %.
  const auto object = testing::MakeCalibrationObject();
  const double sigma = 0.5;
  std::mt19937 rng(3);
  double mean_rms2 = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    const auto rig = testing::MakeRig(1, 100 + t);
    CalibrationOptions options;
    options.refine = (t % 2 == 1);
    const CalibrationResult result = CalibrateCamera(object, ProjectAll(rig.cameras[0], object, sigma, rng), options);
    mean_rms2 += result.rms_per_coordinate_px * result.rms_per_coordinate_px / trials;
  }
  const double n = 2.0 * static_cast<double>(object.size());
  EXPECT_NEAR(mean_rms2 / (sigma * sigma * (n - 11) / n), 1.0, 0.04);
}

TEST(CalibrationTest, RefinementNeverIncreasesReprojectionError) {
  const auto rig = testing::MakeRig(3, 23);
  const auto object = testing::MakeCalibrationObject();
  std::mt19937 rng(4);
  for (const DltCamera& truth : rig.cameras) {
    const auto image = ProjectAll(truth, object, 1.0, rng);
    const CalibrationResult linear = CalibrateCamera(object, image);
    CalibrationOptions options;
    options.refine = true;
    const CalibrationResult refined = CalibrateCamera(object, image, options);
    EXPECT_TRUE(refined.refined);
    EXPECT_LE(refined.rms_per_coordinate_px, linear.rms_per_coordinate_px + 1e-12);
  }
}

TEST(CalibrationTest, FlagsAMisdigitizedPoint) {
  const auto rig = testing::MakeRig(1, 24);
  const auto object = testing::MakeCalibrationObject();
  std::mt19937 rng(5);
  auto image = ProjectAll(rig.cameras[0], object, 0.3, rng);
  image[17] += Eigen::Vector2d(12.0, -9.0);
  CalibrationOptions options;
  options.refine = true;
  const CalibrationResult result = CalibrateCamera(object, image, options);
  EXPECT_TRUE(result.outlier[17]);
  int flagged = 0;
  for (bool b : result.outlier) flagged += b ? 1 : 0;
  EXPECT_LE(flagged, 2);  // 3.5σ: a false flag has probability e^(−3.5²/2) ≈ 0.2 % per point
}

TEST(CalibrationTest, MissingPointsAreSkipped) {
  const auto rig = testing::MakeRig(1, 25);
  const auto object = testing::MakeCalibrationObject();
  std::mt19937 rng(6);
  auto image = ProjectAll(rig.cameras[0], object, 0.0, rng);
  image[3] = Eigen::Vector2d(NAN, NAN);
  const CalibrationResult result = CalibrateCamera(object, image);
  EXPECT_EQ(result.points_used, 47);
  EXPECT_TRUE(std::isnan(result.point_error_px[3]));
  EXPECT_FALSE(result.outlier[3]);
}

void ExpectRefused(const std::vector<Eigen::Vector3d>& object, const std::string& reason) {
  const auto rig = testing::MakeRig(1, 26);
  std::mt19937 rng(7);
  try {
    CalibrateCamera(object, ProjectAll(rig.cameras[0], object, 0.0, rng));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(CalibrationTest, RefusesFivePoints) {
  auto object = testing::MakeCalibrationObject();
  object.resize(5);
  ExpectRefused(object, "only 5 calibration points");
}

TEST(CalibrationTest, RefusesACoplanarObject) {
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) plane.emplace_back(0.03 * i, 0.02 * j, 0.01 + 0.5 * (0.03 * i));  // a tilted plane
  ExpectRefused(plane, "coplanar");
}

TEST(CalibrationTest, RefusesCollinearPoints) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 8; ++i) line.emplace_back(0.01 * i, 0.02 * i, -0.01 * i);
  ExpectRefused(line, "collinear");
}

}  // namespace
}  // namespace hoverlab
