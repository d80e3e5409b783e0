#include "sim/cfd/grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "sim/cfd/diagnostics.h"
#include "sim/cfd/flow_state.h"

namespace hoverlab::cfd {
namespace {

TEST(GridTest, UniformAxisHasEqualWidthsAndMirroredGhosts) {
  const Axis a(AxisSpec{0, 2, 8, false, {}}, "x");
  for (int i = -1; i <= 8; ++i) EXPECT_DOUBLE_EQ(a.width(i), 0.25);
  EXPECT_DOUBLE_EQ(a.center(-1), -0.125);
  EXPECT_DOUBLE_EQ(a.gap(0), 0.25);
  EXPECT_DOUBLE_EQ(a.face_weight(3), 0.5);
}

TEST(GridTest, FocusedStretchingKeepsTheBandUniformAndFillsTheBox) {
  AxisSpec spec{-5, 15, 96, false, {}};
  spec.stretching.type = Stretching::Type::kFocused;
  spec.stretching.fine_min_m = -0.75;
  spec.stretching.fine_max_m = 0.75;
  spec.stretching.fine_cells = 36;
  const Axis a(spec, "x");
  EXPECT_DOUBLE_EQ(a.face(0), -5);
  EXPECT_DOUBLE_EQ(a.face(96), 15);
  // The band's cells are 1.5/36 wide to rounding; growth is geometric and mild.
  double min_w = 1e9, max_w = 0;
  for (int i = 0; i < 96; ++i)
    if (a.center(i) > -0.75 && a.center(i) < 0.75) min_w = std::min(min_w, a.width(i)), max_w = std::max(max_w, a.width(i));
  EXPECT_NEAR(min_w, 1.5 / 36, 1e-12);
  EXPECT_NEAR(max_w, 1.5 / 36, 1e-12);
  // Outside the band the widths grow geometrically, starting from the band's width.
  int first = 0;
  while (a.center(first) < 0.75) ++first;
  const double r = a.width(first) / (1.5 / 36);
  EXPECT_GT(r, 1.01);
  EXPECT_LT(r, 1.3);
  for (int i = first; i < 95; ++i) EXPECT_NEAR(a.width(i + 1) / a.width(i), r, 1e-9) << i;
  // Its fine span is the band; a uniform axis is fine everywhere.
  EXPECT_NEAR(a.FineSpan().first, -0.75, 1e-12);
  EXPECT_NEAR(a.FineSpan().second, 0.75, 1e-12);
  const Axis u(AxisSpec{0, 2, 8, false, {}}, "x");
  EXPECT_EQ(u.FineSpan(), std::make_pair(0.0, 2.0));
}

TEST(GridTest, TanhStretchingIsSymmetricAndPeriodicGhostsWrap) {
  AxisSpec spec{0, 1, 16, true, {}};
  spec.stretching.type = Stretching::Type::kTanh;
  spec.stretching.beta = 1.2;
  const Axis a(spec, "y");
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(a.width(i), a.width(15 - i), 1e-14);
  EXPECT_DOUBLE_EQ(a.width(-1), a.width(15));
  EXPECT_DOUBLE_EQ(a.width(16), a.width(0));
  EXPECT_LT(a.width(0), a.width(8));
}

TEST(GridTest, RejectsAFineBandOutsideTheAxis) {
  AxisSpec spec{0, 1, 16, false, {}};
  spec.stretching.type = Stretching::Type::kFocused;
  spec.stretching.fine_min_m = -1;
  spec.stretching.fine_max_m = 0.5;
  spec.stretching.fine_cells = 8;
  EXPECT_THROW(Axis(spec, "x"), InputError);
}

// The cell LargestCflCell names is the one whose CFL number CflNumber reports: one fast face on a
// stretched grid (its two cells share it; the narrower one has the larger number), then a NaN,
// which counts as the largest wherever it is.
TEST(GridTest, TheLargestCflCellIsWhereTheCflNumberIs) {
  Grid grid;
  AxisSpec x{0, 1, 8, false, {}};
  x.stretching.type = Stretching::Type::kTanh;
  x.stretching.beta = 1.5;
  grid.axis[0] = Axis(x, "x");
  grid.axis[1] = Axis(AxisSpec{0, 1, 6, false, {}}, "y");
  grid.axis[2] = Axis(AxisSpec{0, 1, 4, false, {}}, "z");
  FlowState s = MakeFlowState(grid);
  const double dt = 0.01;
  s.vel[0](5, 2, 1) = 3;  // the face between cells 4 and 5 along x
  s.vel[1](1, 1, 3) = 0.5;
  const CflCell at = LargestCflCell(grid, s.vel, dt);
  const int narrower = grid.axis[0].width(4) < grid.axis[0].width(5) ? 4 : 5;
  EXPECT_EQ(at.i, narrower);
  EXPECT_EQ(at.j, 2);
  EXPECT_EQ(at.k, 1);
  EXPECT_DOUBLE_EQ(at.cfl, dt * 3 / (2 * grid.axis[0].width(narrower)));
  EXPECT_DOUBLE_EQ(at.cfl, CflNumber(grid, s.vel, dt));
  s.vel[2](0, 3, 2) = std::numeric_limits<double>::quiet_NaN();  // the faces of cells (0, 3, 1) and (0, 3, 2)
  const CflCell bad = LargestCflCell(grid, s.vel, dt);
  EXPECT_TRUE(std::isinf(bad.cfl));
  EXPECT_EQ(bad.i, 0);
  EXPECT_EQ(bad.j, 3);
  EXPECT_EQ(bad.k, 1);  // the first in index order
}

}  // namespace
}  // namespace hoverlab::cfd
