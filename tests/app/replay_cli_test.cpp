// hoverlab replay as a user runs it on the shipped 20-wingbeat trial (data/trials/case1_20wb):
// the fit recovers the controller the trial was made with, the report's numbers are the JSON's,
// the images are the size they should be and show something, and a replay that was interrupted
// leaves nothing stale behind when it is run again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;
namespace fs = std::filesystem;

const std::string kTrial = HOVERLAB_DATA_DIR "/trials/case1_20wb";

TEST(ReplayCliTest, RecoversTheTrialsControllerAndReportsIt) {
  TempDir dir;
  const std::string out = dir.File("replay");
  // What an interrupted earlier replay and an older complete one leave behind.
  fs::create_directories(out + ".partial");
  std::ofstream(out + ".partial/half_written.csv") << "1,2\n";
  fs::create_directories(out);
  std::ofstream(out + "/from_an_older_replay.txt") << "stale\n";

  const auto [status, output] =
      testing::RunHoverlab("replay " + kTrial + " --out " + out + " --snapshots 1,10 --map-cells 12");
  ASSERT_EQ(status, 0) << output;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_FALSE(fs::exists(out + "/from_an_older_replay.txt"));

  const auto summary = nlohmann::json::parse(testing::ReadText(out + "/summary.json"));
  const auto truth = nlohmann::json::parse(testing::ReadText(kTrial + "/truth/truth.json"));
  // The trial's own controller inside the fit's 95 % intervals.
  for (const char* key : {"G_C_star", "G_V_star", "t_C_star", "t_V_star"}) {
    const double value = truth["controller"][key].get<double>();
    ASSERT_TRUE(summary["fit"]["ci95"][key].is_array()) << key;
    EXPECT_LE(summary["fit"]["ci95"][key][0].get<double>(), value) << key;
    EXPECT_GE(summary["fit"]["ci95"][key][1].get<double>(), value) << key;
  }
  EXPECT_TRUE(summary["fit"]["identifiable"].get<bool>());

  // Every number the report shows under a data-key is the JSON's, to the 6 digits it prints.
  const std::string html = testing::ReadText(out + "/report.html");
  const std::regex cell(R"re(data-key="([A-Za-z_]+)">([-0-9.e+]+)<)re");
  int compared = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), cell); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1];
    const double shown = std::stod((*it)[2]);
    double expected = 0;
    if (summary["fit"]["estimates"].contains(key)) {
      expected = summary["fit"]["estimates"][key].get<double>();
    } else if (summary["comparison"].contains(key)) {
      expected = summary["comparison"][key].get<double>();
    } else {
      expected = summary["simulation"][key].get<double>();
    }
    EXPECT_NEAR(shown, expected, 5e-6 * std::max(1.0, std::abs(expected))) << key;
    ++compared;
  }
  EXPECT_GE(compared, 10);  // 7 estimates, 2 RMS differences, the peak tilt

  // Side-by-side snapshots: two 200-px frames and a 4-px gap; both halves show a moth.
  for (const char* name : {"snapshots/wingbeat_1_cam1.png", "snapshots/wingbeat_10_cam1.png"}) {
    const auto [width, height] = testing::PngSize(out + "/" + name);
    EXPECT_EQ(width, 404u) << name;
    EXPECT_EQ(height, 200u) << name;
  }
  // The rendered half of each snapshot shows the moth: over 1 % of its pixels differ from the
  // background (the moth fills about 5 % of a 0.14 m field of view).
  for (const auto& halves : summary["views"]["snapshot_nonblank_fraction"]) {
    EXPECT_GT(halves[0].get<double>(), 0.01);
    EXPECT_GT(halves[1].get<double>(), 0.01);
  }
  EXPECT_GT(fs::file_size(out + "/side_by_side.mp4"), 20000u);
  for (const char* figure : {"comparison.png", "parameters.png", "maps/gains/map.png", "maps/latencies/map.png"}) {
    const auto [width, height] = testing::PngSize(out + "/" + figure);
    EXPECT_GT(width, 500u) << figure;
    EXPECT_GT(fs::file_size(out + "/" + figure), 15000u) << figure;  // drawn, not a blank canvas
  }
  EXPECT_NEAR(summary["views"]["video_frames"].get<int>(), 800, 1);
}

TEST(ReplayCliTest, RefusesAFolderWithoutTrialJson) {
  TempDir dir;
  fs::create_directories(dir.File("empty"));
  const auto [status, output] = testing::RunHoverlab("replay " + dir.File("empty") + " --out " + dir.File("r"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("trial.json"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(dir.File("r")));
}

}  // namespace
}  // namespace hoverlab
