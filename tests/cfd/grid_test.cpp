#include "sim/cfd/grid.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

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

}  // namespace
}  // namespace hoverlab::cfd
