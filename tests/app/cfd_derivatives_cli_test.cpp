// hoverlab derivatives --aero cfd end to end on the tiny moth case (tests/data, 24³ cells, 80 steps
// per wingbeat; seven runs of two wingbeats, about 6 s here, a minute under ASan, so validation):
// the file it writes is read by the same reader as a quasi-steady D.json, and the reduced model
// flies with it (`hoverlab simulate --derivatives`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/flight/aero_derivatives.h"
#include "tests/app/run_hoverlab.h"
#include "tests/app/tiny_moth_case.h"

namespace hoverlab {
namespace {

using testing::RunHoverlab;
using testing::TempDir;

TEST(CfdDerivativesCliTest, ACfdDerivativesFileFliesTheReducedModel) {
  TempDir dir;
  nlohmann::json c = nlohmann::json::parse(testing::TinyMothCase());
  c["moth"]["motion"] = "fixed";
  c["moth"].erase("controller");
  c["moth"].erase("initial_tilt_deg");
  const std::string case_path = dir.Write("hover.json", c.dump(2));
  const std::string model = std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json";
  // The CFD's own default steps (cfd::CfdDerivativeOptions), not the quasi-steady 0.01.
  const auto run =
      RunHoverlab("derivatives --aero cfd --model " + model + " --case " + case_path + " --out " + dir.File("d.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  for (int k = 1; k <= 7; ++k)
    EXPECT_NE(run.output.find("run " + std::to_string(k) + "/7"), std::string::npos) << run.output;
  const AeroDerivatives d = ReadAeroDerivatives(dir.File("d.json"));
  EXPECT_EQ(d.aero, "cfd");
  EXPECT_EQ(d.model, model);
  EXPECT_DOUBLE_EQ(d.delta_u_m_s, 0.3);
  EXPECT_DOUBLE_EQ(d.delta_w_m_s, 0.1);
  EXPECT_DOUBLE_EQ(d.delta_q_rad_s, 3.0);
  EXPECT_TRUE(d.D_F.allFinite() && d.D_M.allFinite());
  // The trim values are the trim run's cycle means, as its progress line prints them (6 digits).
  double fx = 0, fz = 0, m = 0;
  const std::size_t at = run.output.find("trim u +0 w +0 m/s q +0 rad/s: wings F_s (");
  ASSERT_NE(at, std::string::npos) << run.output;
  ASSERT_EQ(
      std::sscanf(run.output.c_str() + at, "trim u +0 w +0 m/s q +0 rad/s: wings F_s (%lf, %lf) N M %lf", &fx, &fz, &m),
      3);
  EXPECT_NEAR(d.trim_force_N.x(), fx, 1e-5 * std::abs(fx));
  EXPECT_NEAR(d.trim_force_N.y(), fz, 1e-5 * std::abs(fz));
  EXPECT_NEAR(d.trim_moment_Nm, m, 1e-5 * std::abs(m));
  // Where a quasi-steady D.json works, this one does: the scenario reader and the reduced model.
  const auto sim = RunHoverlab("simulate --scenario " + std::string(HOVERLAB_DATA_DIR) + "/scenarios/case1.json " +
                               "--derivatives " + dir.File("d.json") + " --out " + dir.File("sim"));
  ASSERT_EQ(sim.status, 0) << sim.output;
  const auto summary = nlohmann::json::parse(testing::ReadText(dir.File("sim/summary.json")));
  EXPECT_EQ(summary["scenario"]["derivatives"],
            std::filesystem::absolute(dir.File("d.json")).lexically_normal().string())
      << summary.dump(2);
  // It read this file's trim (JSON numbers round-trip exactly).
  EXPECT_EQ(summary["model"]["derivatives_file_trim_force_N"][0].get<double>(), d.trim_force_N.x());
  EXPECT_EQ(summary["model"]["derivatives_file_trim_moment_Nm"].get<double>(), d.trim_moment_Nm);
}

}  // namespace
}  // namespace hoverlab
