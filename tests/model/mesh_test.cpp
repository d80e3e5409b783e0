#include "sim/model/mesh.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

TriangleMesh UnitCube() {
  TriangleMesh cube;
  cube.name = "cube";
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    cube.triangles.emplace_back(q[0], q[1], q[2]);
    cube.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return cube;
}

TEST(MeshTest, CubeMassPropertiesAreExact) {
  const TriangleMesh cube = UnitCube();
  ASSERT_TRUE(IsClosedAndOriented(cube));
  const SolidProperties p = ComputeSolidProperties(cube);
  EXPECT_NEAR(p.volume_m3, 1.0, 1e-15);
  EXPECT_NEAR((p.centroid_m - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.second_moment_about_centroid_m5 - Eigen::Matrix3d::Identity() / 12).norm(), 0.0, 1e-15);
  EXPECT_NEAR(p.surface_area_m2, 6.0, 1e-15);
  EXPECT_NEAR(p.pitch_inertia_per_density_m5(), 1.0 / 6, 1e-15);
}

TEST(MeshTest, OpenOrMisorientedMeshesAreDetected) {
  TriangleMesh cube = UnitCube();
  std::swap(cube.triangles[0][1], cube.triangles[0][2]);
  EXPECT_FALSE(IsClosedAndOriented(cube));
  cube = UnitCube();
  cube.triangles.pop_back();
  EXPECT_FALSE(IsClosedAndOriented(cube));
}

TEST(MeshTest, ObjRoundTripAndPolygonFaces) {
  testing::TempDir dir;
  const TriangleMesh back = ReadObj(dir.Write("c.obj", MeshToObj(UnitCube(), "a cube\nsecond line")));
  EXPECT_EQ(back.name, "cube");
  EXPECT_EQ(back.vertices, UnitCube().vertices);
  EXPECT_EQ(back.triangles, UnitCube().triangles);
  const TriangleMesh quad = ReadObj(dir.Write("q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 -1//1\n"));
  EXPECT_EQ(quad.triangles.size(), 2u);
  EXPECT_EQ(quad.triangles[1], Eigen::Vector3i(0, 2, 3));
}

TEST(MeshTest, BadObjNamesTheLine) {
  testing::TempDir dir;
  try {
    ReadObj(dir.Write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:4: face refers to vertex 9 of 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadObj(dir.Write("b.obj", "v 0 0\n")), InputError);
  EXPECT_THROW(ReadObj(dir.Write("c.obj", "v 0 0 0\n")), InputError);  // no faces
}

}  // namespace
}  // namespace hoverlab
