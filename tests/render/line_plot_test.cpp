#include "sim/render/line_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

TEST(LinePlotTest, RangesCoverFiniteDataWithPadding) {
  LinePlot plot;
  plot.series.push_back({"a", {0, 1, 2}, {5, NAN, 15}, "b-"});
  const auto [x0, x1] = PlotRange(plot, 0);
  const auto [y0, y1] = PlotRange(plot, 1);
  EXPECT_DOUBLE_EQ(x0, -0.1);
  EXPECT_DOUBLE_EQ(x1, 2.1);
  EXPECT_DOUBLE_EQ(y0, 4.5);
  EXPECT_DOUBLE_EQ(y1, 15.5);
}

TEST(LinePlotTest, WritesAPngOfTheRequestedSize) {
  testing::TempDir dir;
  LinePlot plot;
  plot.width_px = 640;
  plot.height_px = 360;
  plot.series.push_back({"sine", {}, {}, "r-2"});
  for (int i = 0; i < 100; ++i) {
    plot.series[0].x.push_back(i);
    plot.series[0].y.push_back(std::sin(i * 0.1));
  }
  const std::string path = dir.File("p.png");
  WriteLinePlot(plot, path);
  const auto [width, height] = testing::PngSize(path);
  EXPECT_EQ(width, 640u);
  EXPECT_EQ(height, 360u);
  EXPECT_THROW(WriteLinePlot(plot, dir.File("p.jpg")), InputError);
}

}  // namespace
}  // namespace hoverlab
