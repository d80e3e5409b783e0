// The "moth" section of a CFD case: the shipped moth cases load and round-trip through the
// effective config, and bad input is refused with the key that is wrong.
#include "sim/cfd/moth_case.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "sim/cfd/case_file.h"
#include "tests/support/temp_dir.h"

namespace hoverlab::cfd {
namespace {

const std::string kCases = std::string(HOVERLAB_DATA_DIR) + "/cases/";

TEST(MothCaseTest, ShippedMothCasesLoadAndRoundTrip) {
  testing::TempDir dir;
  for (const char* name : {"moth_hover_fixed", "moth_free_open_loop", "moth_free_idealised", "moth_free_case1",
                           "moth_free_case2", "moth_vortex_ring"}) {
    const CfdCase c = LoadCfdCase(kCases + name + ".json");
    ASSERT_TRUE(c.moth.has_value()) << name;
    const CfdCase d = LoadCfdCase(dir.Write(std::string(name) + ".json", CaseToJson(c).dump(2)));
    EXPECT_EQ(CaseToJson(c), CaseToJson(d)) << name;
    // Two cells of the finest spacing: each side of the plate has its own ghost layer.
    EXPECT_NEAR(c.moth->WingThickness(c.MakeGrid()) / c.MakeGrid().min_width(), 2.0, 1e-12);
  }
  const CfdCase fixed = LoadCfdCase(kCases + "moth_hover_fixed.json");
  EXPECT_EQ(fixed.moth->motion, MothCfdSetup::Motion::kFixed);
  const CfdCase case2 = LoadCfdCase(kCases + "moth_free_case2.json");
  EXPECT_EQ(case2.moth->controller.type, ControllerType::kNeurosensory);
  EXPECT_DOUBLE_EQ(case2.moth->controller.G_C_star, 0.25);
}

// Replaces the moth section of the fixed-body case by MOTH and loads it; returns the message.
std::string LoadWithMoth(const std::string& moth) {
  std::ifstream in(kCases + "moth_hover_fixed.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s = s.substr(0, s.find("\"moth\"")) + "\"moth\": " + moth + "\n}\n";
  testing::TempDir dir;
  const std::string path = dir.Write("case.json", s);
  try {
    LoadCfdCase(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MothCaseTest, BadMothSectionsNameTheKey) {
  const std::string model = "\"model\": \"" + std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json\"";
  EXPECT_NE(LoadWithMoth("{" + model + ", \"wing_thickness_cells\": 1}").find("moth.wing_thickness_cells"),
            std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"motion\": \"flying\"}").find("moth.motion"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"motion\": \"free\"}").find("moth.controller"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"controller\": {\"type\": \"idealised\"}}").find("moth.controller"),
            std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"wing_thickness\": 2}").find("wing_thickness"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model +
                         ", \"motion\": \"free\", \"controller\": {\"type\": \"neurosensory\", "
                         "\"G_C_star\": 0.2, \"G_V_star\": 0.1, \"t_C_star\": -1, \"t_V_star\": 1}}")
                .find("t_C_star"),
            std::string::npos);
  EXPECT_EQ(LoadWithMoth("{" + model + "}"), "");
}

}  // namespace
}  // namespace hoverlab::cfd
