#include "sim/render/heat_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

HeatMap Ramp(int nx, int ny) {
  HeatMap map;
  for (int i = 0; i < nx; ++i) map.x.push_back(0.01 * i);
  for (int j = 0; j < ny; ++j) map.y.push_back(0.1 * j);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) map.values.push_back(std::hypot(i, j));
  map.value_min = 0;
  map.value_max = 40;
  map.contour_levels = {20};
  return map;
}

TEST(HeatMapTest, DrawnValuesAreClippedAndMissingOnesDrawnAtTheTop) {
  HeatMap map;
  map.values = {-3, 5, 50, NAN};
  map.value_min = 0;
  map.value_max = 40;
  EXPECT_EQ(DrawnValues(map), (std::vector<double>{0, 5, 40, 40}));
}

TEST(HeatMapTest, WritesAPngOfTheRequestedSize) {
  testing::TempDir dir;
  HeatMap map = Ramp(30, 20);
  map.width_px = 640;
  map.height_px = 480;
  map.marks = {{0.1, 1.0}};
  const std::string path = dir.File("m.png");
  WriteHeatMap(map, path);
  const auto [width, height] = testing::PngSize(path);
  EXPECT_EQ(width, 640u);
  EXPECT_EQ(height, 480u);
}

TEST(HeatMapTest, RefusesBadNamesAndGrids) {
  testing::TempDir dir;
  EXPECT_THROW(WriteHeatMap(Ramp(3, 3), dir.File("m.jpg")), InputError);
  HeatMap bad = Ramp(3, 3);
  bad.values.pop_back();
  EXPECT_THROW(WriteHeatMap(bad, dir.File("m.png")), InputError);
  EXPECT_THROW(WriteHeatMap(Ramp(1, 3), dir.File("m.png")), InputError);
}

}  // namespace
}  // namespace hoverlab
