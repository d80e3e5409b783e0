// The shipped cases load, and the effective config written next to a run loads back to the same
// case (a run can always be reproduced from its outputs).
#include "sim/cfd/case_file.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "sim/cfd/checkpoint.h"
#include "tests/support/temp_dir.h"

namespace hoverlab::cfd {
namespace {

TEST(CaseFileTest, ShippedCasesLoadAndRoundTripThroughTheEffectiveConfig) {
  testing::TempDir dir;
  for (const char* name : {"cavity_re100", "taylor_green_2d", "sphere_re100"}) {
    const CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/" + name + ".json");
    const std::string path = dir.Write(std::string(name) + ".json", CaseToJson(c).dump(2));
    const CfdCase d = LoadCfdCase(path);
    EXPECT_EQ(CaseToJson(c), CaseToJson(d)) << name;
  }
  const CfdCase sphere = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/sphere_re100.json");
  EXPECT_EQ(sphere.MakeBodies().at(0).triangles.size(), 5120u);
  EXPECT_TRUE(sphere.axes[2].periodic == false);
}

TEST(CaseFileTest, CheckpointRoundTripsBitForBitAndRefusesAnotherGrid) {
  testing::TempDir dir;
  const CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/taylor_green_2d.json");
  const Grid g = c.MakeGrid();
  FlowState s = MakeFlowState(g);
  SetInitialCondition(c, g, &s);
  s.step = 17;
  s.has_history = true;
  s.explicit_prev[1](3, 4, 0) = 1.0 / 3;
  WriteCheckpoint(dir.File("c.bin"), g, c.options.dt_s, s);
  const FlowState r = ReadCheckpoint(dir.File("c.bin"), g, c.options.dt_s);
  EXPECT_EQ(CheckpointBytes(g, c.options.dt_s, r), CheckpointBytes(g, c.options.dt_s, s));
  EXPECT_EQ(r.step, 17);
  EXPECT_THROW(ReadCheckpoint(dir.File("c.bin"), g, 2 * c.options.dt_s), InputError);
  const CfdCase cavity = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/cavity_re100.json");
  EXPECT_THROW(ReadCheckpoint(dir.File("c.bin"), cavity.MakeGrid(), c.options.dt_s), InputError);
}

}  // namespace
}  // namespace hoverlab::cfd
