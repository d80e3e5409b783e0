// hoverlab simulate and hoverlab sweep as a user runs them, on the shipped scenarios.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;

const std::string kScenarios = HOVERLAB_DATA_DIR "/scenarios";

int FilesIn(const std::string& dir) {
  return static_cast<int>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(FlightCliTest, SimulateWritesSeriesSummaryAndFigures) {
  TempDir dir;
  const std::string out = dir.File("case1");
  const auto [status, output] = testing::RunHoverlab("simulate --scenario " + kScenarios + "/case1.json --out " + out);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(FilesIn(out), 5);  // no temporaries left
  const CsvTable series = ReadCsv(out + "/timeseries.csv");
  EXPECT_EQ(series.header,
            (std::vector<std::string>{"t_s", "t_over_T", "x_h_m", "z_h_m", "body_pitch_deg", "stroke_plane_deg",
                                      "stroke_plane_rel_body_deg", "u_m_s", "w_m_s", "T_C_Nm", "M_a_Nm"}));
  EXPECT_EQ(series.rows.size(), 1001u);  // 20 wingbeats of 50 steps, both ends
  EXPECT_EQ(ReadCsv(out + "/cycles.csv").rows.size(), 20u);
  const auto summary = nlohmann::json::parse(testing::ReadText(out + "/summary.json"));
  EXPECT_FALSE(summary["diverged"].get<bool>());
  EXPECT_GT(summary["peak_tilt_deg"].get<double>(), 1.0);
  EXPECT_LT(summary["peak_tilt_deg"].get<double>(), 20.0);
  EXPECT_LT(summary["growth_rate_per_s"].get<double>(), 0.0);
  EXPECT_EQ(summary["scenario"]["controller"]["G_C_star"].get<double>(), 0.2);
  for (const char* figure : {"pitch.png", "torques.png"}) {
    EXPECT_GT(std::filesystem::file_size(out + "/" + figure), 10000u) << figure;  // drawn, not empty
  }
}

TEST(FlightCliTest, OpenLoopDivergesAndSaysSo) {
  TempDir dir;
  const auto [status, output] =
      testing::RunHoverlab("simulate --scenario " + kScenarios + "/open_loop.json --out " + dir.File("o"));
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("diverged at t/T"), std::string::npos) << output;
  const auto summary = nlohmann::json::parse(testing::ReadText(dir.File("o/summary.json")));
  EXPECT_TRUE(summary["diverged"].get<bool>());
  EXPECT_GT(summary["growth_rate_per_s"].get<double>(), 0.0);
}

TEST(FlightCliTest, SweepWritesTheMapItsSummaryAndFigure) {
  TempDir dir;
  const std::string out = dir.File("map");
  const auto [status, output] =
      testing::RunHoverlab("sweep --scenario " + kScenarios + "/case1.json --vary latencies --n 6 --out " + out);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(FilesIn(out), 3);
  const CsvTable map = ReadCsv(out + "/map.csv");
  EXPECT_EQ(map.header, (std::vector<std::string>{"G_C_star", "G_V_star", "t_C_star", "t_V_star", "peak_tilt_deg",
                                                  "diverged", "growth_rate_per_s"}));
  ASSERT_EQ(map.rows.size(), 36u);
  EXPECT_EQ(map.rows.back()[2], 1.0);   // t_C* reaches the study's 1
  EXPECT_EQ(map.rows.back()[3], 20.0);  // t_V* its 20
  EXPECT_EQ(map.rows.back()[0], 0.2);   // gains from the scenario
  const auto summary = nlohmann::json::parse(testing::ReadText(out + "/map.json"));
  EXPECT_EQ(summary["n_x"].get<int>(), 6);
  EXPECT_GT(std::filesystem::file_size(out + "/map.png"), 10000u);
}

TEST(FlightCliTest, BadInputExitsWith2AndWritesNothing) {
  TempDir dir;
  const std::string out = dir.File("out");
  const std::string model = HOVERLAB_DATA_DIR "/moth/manduca_trimmed.json";
  const std::string derivatives = HOVERLAB_DATA_DIR "/moth/derivatives_quasi_steady.json";
  auto scenario = [&](const std::string& controller, const std::string& extra) {
    return dir.Write("s.json", R"({"model": ")" + model + R"(", "derivatives": ")" + derivatives +
                                   R"(", "controller": )" + controller + R"(, "duration_wingbeats": 2)" + extra + "}");
  };
  const std::string neuro =
      R"({"type": "neurosensory", "G_C_star": 0.2, "G_V_star": 0.1, "t_C_star": 0.1, "t_V_star": 1})";
  auto expect_refused = [&](const std::string& args, const std::string& message) {
    const auto [status, output] = testing::RunHoverlab(args + " --out " + out);
    EXPECT_EQ(status, 2) << output;
    EXPECT_NE(output.find(message), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  };
  expect_refused("simulate --scenario " + scenario(neuro, R"(, "colour": "red")"), "colour: unknown key");
  expect_refused(
      "simulate --scenario " +
          scenario(R"({"type": "neurosensory", "G_C_star": 0.2, "G_V_star": 0.1, "t_C_star": -1, "t_V_star": 1})", ""),
      "controller.t_C_star: a latency cannot be negative");
  expect_refused("simulate --scenario " + scenario(neuro, "") + " --derivatives " + dir.File("none.json"),
                 "none.json: cannot open file");
  expect_refused("sweep --scenario " + scenario(R"({"type": "idealised"})", ""), "a sweep varies a neurosensory");
  expect_refused("sweep --vary speeds --scenario " + scenario(neuro, ""), "--vary: expected gains or latencies");
  expect_refused("sweep --scenario " + scenario(neuro, "") + " --x-range 0.5,0.1", "--x-range");
}

}  // namespace
}  // namespace hoverlab
