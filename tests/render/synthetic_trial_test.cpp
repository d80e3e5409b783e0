#include "sim/render/synthetic_trial.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "calib/dltdv_files.h"
#include "core/input_error.h"
#include "sim/render/gl_camera.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

const MothModel& ShippedMoth() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

SyntheticTrialTruth Hover() {
  SyntheticTrialTruth truth;
  truth.pose = [](double t) {
    return MothPose{Eigen::Vector3d(0.002 * t, 0, -0.001 * t), ShippedMoth().body_pitch_rad + 0.1 * t, ShippedMoth().stroke_plane_rad, t};
  };
  truth.description = {{"what", "test"}};
  return truth;
}

SyntheticTrialOptions Small(bool matlab_digits) {
  SyntheticTrialOptions options;
  options.rig.width_px = options.rig.height_px = 64;
  options.frames = 6;
  options.matlab_digits = matlab_digits;
  return options;
}

TEST(SyntheticTrialTest, TruthProjectsThroughItsOwnDltToItsDigitizedPoints) {
  for (bool matlab : {false, true}) {
    testing::TempDir dir;
    const std::string trial = dir.File("trial");
    SyntheticTrialOptions options = Small(matlab);
    WriteSyntheticTrial(ShippedMoth(), Hover(), options, trial);
    const auto cameras = ReadDltCoefficients(trial + "/calibration/coefs.csv");
    ASSERT_EQ(cameras.size(), 6u);
    const PointTracks3d truth = ReadXyzpts(trial + "/truth/xyzpts.csv");
    const PointTracks2d digitized = ReadXypts(trial + "/points/xypts.csv");
    ASSERT_EQ(truth.num_frames, 6);
    double worst = 0;
    for (int f = 0; f < truth.num_frames; ++f)
      for (int p = 0; p < 4; ++p)
        for (int c = 0; c < 6; ++c) {
          worst = std::max(worst, (cameras[c].Project(truth.x_in_lab[truth.index(f, p)]) - digitized.at(f, p, c)).norm());
        }
    // The digitized points carry σ = 0.2 px per coordinate on purpose; no point may be off by more
    // than 5σ√2 (a bug in projection or file precision would be pixels), and the RMS must be
    // within the 0.5 px. MATLAB's 5 digits add ≈ 0.01 px here.
    EXPECT_LT(worst, 5 * 0.2 * std::sqrt(2.0)) << (matlab ? "5 digits" : "full precision");
    double sum = 0;
    int n = 0;
    for (int f = 0; f < truth.num_frames; ++f)
      for (int p = 0; p < 4; ++p)
        for (int c = 0; c < 6; ++c) {
          sum += (cameras[c].Project(truth.x_in_lab[truth.index(f, p)]) - digitized.at(f, p, c)).squaredNorm();
          ++n;
        }
    EXPECT_LT(std::sqrt(sum / n), 0.5);  // RMS within the 0.5 px
    for (const char* file : {"trial.json", "calibration/frame.csv", "calibration/cal_xypts.csv",
                             "calibration/images/cam6.png", "videos/cam1.mp4", "truth/angles.csv", "truth/truth.json"}) {
      EXPECT_TRUE(std::filesystem::exists(trial + "/" + file)) << file;
    }
  }
}

TEST(SyntheticTrialTest, DeterministicForASeedAndNeverOverwrites) {
  testing::TempDir dir;
  WriteSyntheticTrial(ShippedMoth(), Hover(), Small(false), dir.File("a"));
  WriteSyntheticTrial(ShippedMoth(), Hover(), Small(false), dir.File("b"));
  EXPECT_EQ(testing::ReadText(dir.File("a/points/xypts.csv")), testing::ReadText(dir.File("b/points/xypts.csv")));
  EXPECT_EQ(testing::ReadText(dir.File("a/videos/cam3.mp4")), testing::ReadText(dir.File("b/videos/cam3.mp4")));
  EXPECT_EQ(testing::ReadText(dir.File("a/calibration/images/cam2.png")),
            testing::ReadText(dir.File("b/calibration/images/cam2.png")));
  SyntheticTrialOptions other = Small(false);
  other.seed = 2;
  WriteSyntheticTrial(ShippedMoth(), Hover(), other, dir.File("c"));
  EXPECT_NE(testing::ReadText(dir.File("a/points/xypts.csv")), testing::ReadText(dir.File("c/points/xypts.csv")));
  EXPECT_THROW(WriteSyntheticTrial(ShippedMoth(), Hover(), Small(false), dir.File("a")), InputError);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 3);  // no temporaries left
}

TEST(SyntheticTrialTest, TrailsAreDrawnIntoTheVideos) {
  testing::TempDir dir;
  SyntheticTrialOptions plain = Small(false), trails = Small(false);
  trails.trail_frames = 5;
  WriteSyntheticTrial(ShippedMoth(), Hover(), plain, dir.File("plain"));
  WriteSyntheticTrial(ShippedMoth(), Hover(), trails, dir.File("trails"));
  EXPECT_NE(testing::ReadText(dir.File("plain/videos/cam1.mp4")), testing::ReadText(dir.File("trails/videos/cam1.mp4")));
  EXPECT_EQ(testing::ReadText(dir.File("plain/points/xypts.csv")), testing::ReadText(dir.File("trails/points/xypts.csv")));
}

TEST(SyntheticTrialTest, BadCamerasAreRefused) {
  DltCamera degenerate;
  degenerate.L = {1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 0};
  EXPECT_THROW(GlCameraFromDlt(degenerate, 64, 64, Eigen::Vector3d::Zero()), InputError);
}

}  // namespace
}  // namespace hoverlab

namespace hoverlab {
namespace {

TEST(ShippedTrialTest, TruthProjectsThroughItsOwnDltToItsDigitizedPointsWithinHalfAPixel) {
  const std::string trial = std::string(HOVERLAB_DATA_DIR) + "/trials/case1_synthetic";
  const auto cameras = ReadDltCoefficients(trial + "/calibration/coefs.csv");
  const PointTracks3d truth = ReadXyzpts(trial + "/truth/xyzpts.csv");
  const PointTracks2d digitized = ReadXypts(trial + "/points/xypts.csv");
  ASSERT_EQ(static_cast<int>(cameras.size()), digitized.num_cameras);
  ASSERT_EQ(truth.num_frames, digitized.num_frames);
  double sum = 0;
  int n = 0;
  for (int f = 0; f < truth.num_frames; ++f)
    for (int p = 0; p < truth.num_points(); ++p)
      for (int c = 0; c < digitized.num_cameras; ++c) {
        sum += (cameras[c].Project(truth.x_in_lab[truth.index(f, p)]) - digitized.at(f, p, c)).squaredNorm();
        ++n;
      }
  // The digitized points carry σ = 0.2 px per coordinate (PROVENANCE.md): RMS ≈ 0.28 px.
  EXPECT_LT(std::sqrt(sum / n), 0.5);
  EXPECT_GT(std::sqrt(sum / n), 0.1);  // and they are not the exact projections
}

}  // namespace
}  // namespace hoverlab
