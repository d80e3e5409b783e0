// hoverlab derivatives --aero cfd and hoverlab trim --aero cfd as a user runs them on the tiny moth
// case (tests/data, 24³ cells, 80 steps per wingbeat): bad input refused with status 2 and nothing
// written, a flow that goes non-finite stopped with status 3 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_hoverlab.h"
#include "tests/app/tiny_moth_case.h"

namespace hoverlab {
namespace {

using testing::RunHoverlab;
using testing::TempDir;

const std::string kModel = std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json";

// The tiny case with its moth held fixed in the hover posture, changed by EDIT.
template <typename Edit>
std::string TinyHoverCase(TempDir& dir, const std::string& name, Edit edit) {
  nlohmann::json c = nlohmann::json::parse(testing::TinyMothCase());
  c["moth"]["motion"] = "fixed";
  c["moth"].erase("controller");
  c["moth"].erase("initial_tilt_deg");
  edit(c);
  return dir.Write(name, c.dump(2));
}

struct Refusal {
  std::string args, expected;  // the command line after the model and output, and what the message names
};

// COMMAND --model kModel --out OUT with each refusal's arguments: status 2, the message names what
// it expects, OUT not written.
template <std::size_t N>
void ExpectRefused(const std::string& command, const std::string& out, const Refusal (&refusals)[N]) {
  for (const Refusal& r : refusals) {
    const auto run = RunHoverlab(command + " --model " + kModel + " --out " + out + " " + r.args);
    EXPECT_EQ(run.status, 2) << command << " " << r.args << "\n" << run.output;
    EXPECT_NE(run.output.find(r.expected), std::string::npos) << command << " " << r.args << "\n" << run.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << command << " " << r.args;
  }
}

TEST(DerivativesCliTest, BadCfdRequestsExitWith2AndWriteNothing) {
  TempDir dir;
  const std::string hover = TinyHoverCase(dir, "hover.json", [](nlohmann::json&) {});
  const std::string uneven = TinyHoverCase(dir, "dt.json", [](nlohmann::json& c) { c["time"]["dt_s"] = 0.0003; });
  const std::string tilted = dir.Write("tilted.json", testing::TinyMothCase());
  const std::string cavity = std::string(HOVERLAB_DATA_DIR) + "/cases/cavity_re100.json";
  const Refusal refusals[] = {
      {"--aero cfd --case " + dir.File("nope.json"), "nope.json: --case: no such file"},
      {"--aero cfd --case " + cavity, "no \"moth\" section"},
      {"--aero cfd --case " + uneven, "time.dt_s"},
      {"--aero cfd --case " + tilted, "moth.initial_tilt_deg"},
      {"--aero cfd --case " + hover + " --delta-w 0", "delta_w_m_s"},
      {"--aero cfd --case " + hover + " --wingbeats 1", "wingbeats"},
      {"--aero quasi-steady --case " + hover, "--case: only --aero cfd"},
      {"--wingbeats 3", "--wingbeats: only --aero cfd"},
      {"--developed 2", "--developed: only --aero cfd"},
      {"--aero cfd --case " + hover + " --developed -1", "developed wingbeats"},
      {"--aero navier-stokes", "--aero"},
  };
  ExpectRefused("derivatives", dir.File("d.json"), refusals);
}

TEST(DerivativesCliTest, AFlowThatGoesNonFiniteExitsWith3AndWritesNothing) {
  TempDir dir;
  // Vortices of 200 m/s on 6.7 mm cells with a 0.5 ms step: CFL ≈ 15, explicit advection blows up
  // within a few steps of the first run.
  const std::string c = TinyHoverCase(dir, "wild.json", [](nlohmann::json& j) {
    j["initial"] = {{"type", "taylor_green"}, {"velocity_m_s", 200}, {"wavenumber_1_m", 39.27}};
  });
  const auto run =
      RunHoverlab("derivatives --aero cfd --model " + kModel + " --case " + c + " --out " + dir.File("d.json"));
  EXPECT_EQ(run.status, 3) << run.output;
  EXPECT_NE(run.output.find("non-finite"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("run 2/7"), std::string::npos) << "runs after the diverged one\n" << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("d.json")));
}

TEST(TrimCliTest, BadCfdTrimRequestsExitWith2AndWriteNothing) {
  TempDir dir;
  const std::string hover = TinyHoverCase(dir, "hover.json", [](nlohmann::json&) {});
  const std::string tilted = dir.Write("tilted.json", testing::TinyMothCase());
  const std::string cavity = std::string(HOVERLAB_DATA_DIR) + "/cases/cavity_re100.json";
  const Refusal refusals[] = {
      {"--aero cfd --case " + dir.File("nope.json"), "nope.json: --case: no such file"},
      {"--aero cfd --case " + cavity, "no \"moth\" section"},
      {"--aero cfd --case " + tilted, "moth.initial_tilt_deg"},
      {"--aero cfd --case " + hover + " --wingbeats 1", "wingbeats"},
      {"--aero cfd --case " + hover + " --iterations 0", "iterations"},
      {"--aero cfd --case " + hover + " --tolerance 0", "tolerance"},
      {"--case " + hover, "--case: only --aero cfd"},
      {"--iterations 3", "--iterations: only --aero cfd"},
      {"--aero lattice-boltzmann", "--aero"},
  };
  ExpectRefused("trim", dir.File("t.json"), refusals);
}

TEST(TrimCliTest, ACfdTrimThatGoesNonFiniteExitsWith3AndWritesNothing) {
  TempDir dir;
  const std::string c = TinyHoverCase(dir, "wild.json", [](nlohmann::json& j) {
    j["initial"] = {{"type", "taylor_green"}, {"velocity_m_s", 200}, {"wavenumber_1_m", 39.27}};
  });
  const auto run = RunHoverlab("trim --aero cfd --model " + kModel + " --case " + c + " --out " + dir.File("t.json"));
  EXPECT_EQ(run.status, 3) << run.output;
  EXPECT_NE(run.output.find("non-finite"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("run 2:"), std::string::npos) << "runs after the diverged one\n" << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.json")));
}

}  // namespace
}  // namespace hoverlab
