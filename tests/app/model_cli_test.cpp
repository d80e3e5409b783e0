// hoverlab trim / derivatives / mesh / figure as a user runs them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/flight/aero_derivatives.h"
#include "sim/model/mesh.h"
#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::RunHoverlab;
using testing::TempDir;

const std::string kMoth = std::string(HOVERLAB_DATA_DIR) + "/moth/";

TEST(ModelCliTest, DerivativesOfTheShippedTrimmedMothMatchTheShippedFile) {
  TempDir dir;
  const auto run = RunHoverlab("derivatives --aero quasi-steady --model " + kMoth + "manduca_trimmed.json --out " +
                               dir.File("d.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  const AeroDerivatives made = ReadAeroDerivatives(dir.File("d.json"));
  const AeroDerivatives shipped = ReadAeroDerivatives(kMoth + "derivatives_quasi_steady.json");
  // The shipped file is what this command wrote; if the aerodynamics change, remake it (PROVENANCE.md).
  EXPECT_NEAR((made.D_F - shipped.D_F).norm(), 0.0, 1e-9 * shipped.D_F.norm());
  EXPECT_NEAR((made.D_M - shipped.D_M).norm(), 0.0, 1e-9 * shipped.D_M.norm());
}

TEST(ModelCliTest, MeshAndFigureWriteTheirFiles) {
  TempDir dir;
  const auto mesh = RunHoverlab("mesh --model " + kMoth + "manduca_trimmed.json --out-dir " + dir.File("m"));
  ASSERT_EQ(mesh.status, 0) << mesh.output;
  EXPECT_TRUE(IsClosedAndOriented(ReadObj(dir.File("m/body.obj"))));
  EXPECT_TRUE(IsClosedAndOriented(ReadObj(dir.File("m/wing.obj"))));
  const auto figure = RunHoverlab("figure wingbeat --model " + kMoth + "manduca_trimmed.json --out " + dir.File("f.png"));
  ASSERT_EQ(figure.status, 0) << figure.output;
  EXPECT_GT(std::filesystem::file_size(dir.File("f.png")), 10000u);
}

TEST(ModelCliTest, BadModelsAndRequestsExitWith2AndWriteNothing) {
  TempDir dir;
  std::ifstream in(kMoth + "manduca.json");
  nlohmann::json model = nlohmann::json::parse(in);
  model["wing"]["mass_kg"] = -1e-5;
  const std::string bad = dir.Write("bad.json", model.dump());
  const auto trim = RunHoverlab("trim --model " + bad + " --out " + dir.File("t.json"));
  EXPECT_EQ(trim.status, 2);
  EXPECT_NE(trim.output.find("bad.json: wing.mass_kg"), std::string::npos) << trim.output;
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.json")));
  const auto delta = RunHoverlab("derivatives --model " + kMoth + "manduca.json --delta-u -1 --out " + dir.File("d.json"));
  EXPECT_EQ(delta.status, 2);
  EXPECT_NE(delta.output.find("delta_u_m_s"), std::string::npos) << delta.output;
}

}  // namespace
}  // namespace hoverlab
