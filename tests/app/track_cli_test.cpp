// hoverlab track and synth as a user runs them.
#include <gtest/gtest.h>

#include <filesystem>

#include "calib/dltdv_files.h"
#include "calib/reconstruction.h"
#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::RunHoverlab;
using testing::TempDir;

const std::string kTrial = std::string(HOVERLAB_DATA_DIR) + "/trials/case1_synthetic";

TEST(TrackCliTest, TracksTheShippedTrial) {
  TempDir dir;
  const auto run = RunHoverlab("track --trial " + kTrial + " --seeds " + kTrial + "/points/seeds.csv --out " +
                               dir.File("xypts.csv"));
  ASSERT_EQ(run.status, 0) << run.output;
  const PointTracks2d tracked = ReadXypts(dir.File("xypts.csv"));
  const PointTracks3d xyz = Reconstruct(ReadDltCoefficients(kTrial + "/calibration/coefs.csv"), tracked);
  const PointTracks3d truth = ReadXyzpts(kTrial + "/truth/xyzpts.csv");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < xyz.x_in_lab.size(); ++i) {
    if (!xyz.x_in_lab[i].allFinite()) continue;
    sum += (xyz.x_in_lab[i] - truth.x_in_lab[i]).squaredNorm();
    ++n;
  }
  EXPECT_GT(10 * n, 9 * static_cast<int>(xyz.x_in_lab.size()));
  // All four points together on the shipped 200-px trial (0.7 mm per pixel): measured 0.79 mm RMS
  // (head 0.44, abdomen tip 0.69, wingtips 0.94 and 0.97 mm); point_tracker_test checks each
  // point at 256 px against the bounds. The abdomen tip is above their 0.5 mm here because
  // this trial pitches the moth by 17° (44° → 27°) and its templates are the frame-0 views.
  // 1.2 mm leaves room for codec and noise draws; the tracker before the template fixes measured
  // 4.6 mm.
  EXPECT_LT(std::sqrt(sum / n), 1.2e-3);
}

TEST(TrackCliTest, BadInputsExitWith2) {
  TempDir dir;
  const auto no_trial = RunHoverlab("track --trial " + dir.File("none") + " --seeds x.csv --out " + dir.File("o.csv"));
  EXPECT_EQ(no_trial.status, 2);
  EXPECT_NE(no_trial.output.find("trial.json: cannot open"), std::string::npos) << no_trial.output;
  const std::string seeds = dir.Write("seeds.csv", "head_cam1_U,head_cam1_V\n10,10\n");
  const auto cameras = RunHoverlab("track --trial " + kTrial + " --seeds " + seeds + " --out " + dir.File("o.csv"));
  EXPECT_EQ(cameras.status, 2);
  EXPECT_NE(cameras.output.find("has 1 cameras"), std::string::npos) << cameras.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.csv")));
  const auto exists = RunHoverlab("synth --scenario " + std::string(HOVERLAB_DATA_DIR) +
                                  "/scenarios/case1.json --out " + kTrial + " --frames 2");
  EXPECT_EQ(exists.status, 2);
  EXPECT_NE(exists.output.find("exists already"), std::string::npos) << exists.output;
}

}  // namespace
}  // namespace hoverlab
