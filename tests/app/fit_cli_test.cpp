// hoverlab fit as a user runs it: on the kinematics of a reduced-model run of the study's Case 1
// (written as kinematics.csv), and on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;

const std::string kCase1 = HOVERLAB_DATA_DIR "/scenarios/case1.json";

// `hoverlab simulate` of Case 1, its body pitch and stroke plane as a kinematics.csv (one row per
// integrator node, 0.8 ms; WITH_STROKE false leaves that column out).
std::string SimulatedKinematics(const TempDir& dir, bool with_stroke = true) {
  const auto [status, output] = testing::RunHoverlab("simulate --scenario " + kCase1 + " --out " + dir.File("sim"));
  EXPECT_EQ(status, 0) << output;
  const CsvTable series = ReadCsv(dir.File("sim/timeseries.csv"));
  const std::string path = dir.File(with_stroke ? "kinematics.csv" : "no_stroke.csv");
  std::ofstream out(path);
  out << "time_s,frame,body_pitch_deg" << (with_stroke ? ",stroke_plane_deg" : "") << ",flags\n";
  out.precision(17);
  for (std::size_t i = 0; i < series.rows.size(); ++i) {
    out << series.rows[i][0] << ',' << i << ',' << series.rows[i][4];
    if (with_stroke) out << ',' << series.rows[i][5];
    out << ",0\n";
  }
  return path;
}

TEST(FitCliTest, RecoversCaseOneAndWritesItsOutputs) {
  TempDir dir;
  const std::string kinematics = SimulatedKinematics(dir);
  // Start away from the truth: the scenario's values are the fit's start.
  std::ofstream(dir.File("start.json")) << R"({"model": ")" HOVERLAB_DATA_DIR R"(/moth/manduca_trimmed.json",
    "derivatives": ")" HOVERLAB_DATA_DIR R"(/moth/derivatives_quasi_steady.json",
    "controller": {"type": "neurosensory", "G_C_star": 0.1, "G_V_star": 0.3, "t_C_star": 0.3, "t_V_star": 2},
    "perturbation": {"initial_tilt_deg": 5}, "duration_wingbeats": 20})";
  const std::string out = dir.File("fit");
  const auto [status, output] = testing::RunHoverlab("fit --scenario " + dir.File("start.json") + " --kinematics " +
                                                     kinematics + " --out " + out);
  ASSERT_EQ(status, 0) << output;
  const auto fit = nlohmann::json::parse(testing::ReadText(out + "/fit.json"));
  // Noise-free data from the model itself at its own nodes (and 6 significant digits in the CSV):
  // the estimates equal the truth to far better than 1e-3.
  EXPECT_NEAR(fit["estimates"]["G_C_star"].get<double>(), 0.2, 1e-3);
  EXPECT_NEAR(fit["estimates"]["G_V_star"].get<double>(), 0.1, 1e-3);
  EXPECT_NEAR(fit["estimates"]["t_C_star"].get<double>(), 0.1, 1e-3);
  EXPECT_NEAR(fit["estimates"]["t_V_star"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(fit["estimates"]["initial_tilt_deg"].get<double>(), 10.0, 1e-3);
  for (const char* key : {"G_C_star", "G_V_star", "t_C_star", "t_V_star", "initial_tilt_deg"}) {
    ASSERT_TRUE(fit["ci95"][key].is_array()) << key;
    EXPECT_LE(fit["ci95"][key][0].get<double>(), fit["estimates"][key].get<double>()) << key;
    EXPECT_GE(fit["ci95"][key][1].get<double>(), fit["estimates"][key].get<double>()) << key;
  }
  EXPECT_TRUE(fit["identifiable"].get<bool>());
  EXPECT_EQ(fit["termination"].get<std::string>(), "CONVERGENCE");
  EXPECT_GT(fit["iterations"].get<int>(), 0);
  EXPECT_EQ(ReadCsv(out + "/fitted.csv").rows.size(), 1001u);
  for (const char* figure : {"fit.png", "residuals.png", "profile_t_C.png", "profile_t_V.png"}) {
    EXPECT_GT(std::filesystem::file_size(out + "/" + figure), 10000u) << figure;
  }
  // The fitted scenario simulates again.
  const auto again = testing::RunHoverlab("simulate --scenario " + out + "/fitted_scenario.json --out " + dir.File("re"));
  EXPECT_EQ(again.status, 0) << again.output;
}

TEST(FitCliTest, RefusesKinematicsWithoutTheStrokePlaneAndWritesNothing) {
  TempDir dir;
  const std::string kinematics = SimulatedKinematics(dir, /*with_stroke=*/false);
  const std::string out = dir.File("fit");
  const auto [status, output] =
      testing::RunHoverlab("fit --scenario " + kCase1 + " --kinematics " + kinematics + " --out " + out);
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("stroke_plane_deg"), std::string::npos) << output;
  EXPECT_NE(output.find("no_stroke.csv"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(out + "/fit.json"));
}

TEST(FitCliTest, RefusesATrialShorterThanTheScenariosLatency) {
  TempDir dir;
  const std::string path = dir.File("short.csv");
  std::ofstream out(path);
  out << "time_s,body_pitch_deg,stroke_plane_deg\n";
  for (int i = 0; i < 30; ++i) out << i * 1e-3 << ",44," << (i > 5 ? "10" : "NaN") << "\n";  // 0.73 wingbeats
  out.close();
  const auto [status, output] =
      testing::RunHoverlab("fit --scenario " + kCase1 + " --kinematics " + path + " --out " + dir.File("fit"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("latency"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("fit/fit.json")));
}

}  // namespace
}  // namespace hoverlab
