#include "sim/model/moth_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/model/body_shape.h"
#include "sim/model/mass_properties.h"

namespace hoverlab {
namespace {

const MothModel& Model() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca.json");
  return model;
}

TEST(MothMeshesTest, MeshesAreClosedSolids) {
  EXPECT_TRUE(IsClosedAndOriented(BodyMesh(Model())));
  EXPECT_TRUE(IsClosedAndOriented(WingMesh(Model())));
  EXPECT_GT(ComputeSolidProperties(BodyMesh(Model())).volume_m3, 0);
}

// Every triangle's mirror image in y is a triangle of the body (vertex for vertex, to round-off),
// at the CFD's ring of 12 and the default 36: the surface, not only its vertices, is symmetric, so
// the nearest surface points of mirror-image grid points are mirror images (cfd/moth_flow_test.cpp).
TEST(MothMeshesTest, BodyMeshIsItsOwnMirrorImage) {
  for (int ring : {12, 36}) {
    const TriangleMesh body = BodyMesh(Model(), 20, ring);
    auto centroid = [&](const Eigen::Vector3i& t) {
      return (body.vertices[t[0]] + body.vertices[t[1]] + body.vertices[t[2]]) / 3;
    };
    double worst = 0;
    for (const Eigen::Vector3i& t : body.triangles) {
      const Eigen::Vector3d mirrored = centroid(t).cwiseProduct(Eigen::Vector3d(1, -1, 1));
      double nearest = 1;
      for (const Eigen::Vector3i& u : body.triangles) nearest = std::min(nearest, (centroid(u) - mirrored).norm());
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 1e-15) << ring;
  }
}

TEST(MothMeshesTest, BodyMeshMassPropertiesAgreeWithTheModelWithin2Percent) {
  const MassProperties mp = ComputeMassProperties(Model());
  const SolidProperties b = ComputeSolidProperties(BodyMesh(Model()));
  const auto [tail, nose] = BodyExtent(Model());
  EXPECT_NEAR(b.volume_m3 * mp.body_density_kg_m3 / mp.body_mass_kg, 1.0, 0.02);
  EXPECT_NEAR(b.centroid_m.x(), mp.body_com_in_body_m.x(), 0.02 * (nose - tail));
  EXPECT_NEAR(b.centroid_m.z(), mp.body_com_in_body_m.y(), 0.02 * (nose - tail));
  EXPECT_NEAR(std::abs(b.centroid_m.y()), 0.0, 1e-12);  // left-right symmetric
  EXPECT_NEAR(mp.body_density_kg_m3 * b.pitch_inertia_per_density_m5() / mp.body_pitch_inertia_kg_m2, 1.0, 0.02);
}

TEST(MothMeshesTest, WingMeshMassPropertiesAgreeWithTheModelWithin2Percent) {
  const MassProperties mp = ComputeMassProperties(Model());
  const SolidProperties w = ComputeSolidProperties(WingMesh(Model()));
  const double density = mp.wing_areal_density_kg_m2 / Model().wing.thickness_m;
  EXPECT_NEAR(w.volume_m3 * density / Model().wing.mass_kg, 1.0, 0.02);
  EXPECT_NEAR(w.volume_m3 / Model().wing.thickness_m / mp.wing_area_m2, 1.0, 0.02);
  // The spanwise centre of area, ∫ c r dr / ∫ c dr, from the planform directly.
  double first = 0, area = 0;
  for (int i = 0; i < 1000; ++i) {
    const double r = (i + 0.5) / 1000;
    first += Model().wing.planform.ChordOverMean(r) * r;
    area += Model().wing.planform.ChordOverMean(r);
  }
  EXPECT_NEAR(w.centroid_m.y() / (first / area * Model().wing.length_m), 1.0, 0.02);
}

// Half-round edges: a closed solid whose volume is the stadium section's, (c − t) t + π t²/4 per
// unit span for a rectangle of chord c and thickness t, less the inscribed polygons' shortfall
// (2 half circles of n segments: (π − n sin(π/n)) t²/4 in all), to round-off.
TEST(MothMeshesTest, RoundEdgedWingIsAClosedStadiumSlab) {
  MothModel plate = Model();
  plate.wing.planform.r_over_R = {0, 1};
  plate.wing.planform.chord_over_mean = {1, 1};
  plate.wing.thickness_m = 0.004;
  const double c = plate.wing.mean_chord_m, t = plate.wing.thickness_m, span = plate.wing.length_m;
  for (int n : {1, 4, 12}) {
    const TriangleMesh wing = WingMesh(plate, 8, n);
    EXPECT_TRUE(IsClosedAndOriented(wing)) << n;
    const double section = (c - t) * t + n * std::sin(std::numbers::pi / n) * t * t / 4;
    EXPECT_NEAR(ComputeSolidProperties(wing).volume_m3 / (section * span), 1.0, 1e-12) << n;
  }
  // Square edges (the default) keep the rectangle's volume.
  EXPECT_NEAR(ComputeSolidProperties(WingMesh(plate, 8)).volume_m3 / (c * t * span), 1.0, 1e-12);
}

TEST(MothMeshesTest, EllipsoidMeshConvergesToTheEllipsoid) {
  MothModel one = Model();
  one.body_segments = {{"egg", Eigen::Vector2d(0.0, 0.0), Eigen::Vector3d(0.02, 0.006, 0.004)}};
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.02 * 0.006 * 0.004;
  const double coarse = ComputeSolidProperties(BodyMesh(one, 20, 12)).volume_m3;
  const double fine = ComputeSolidProperties(BodyMesh(one, 40, 24)).volume_m3;
  // Inscribed polyhedra: second-order convergence, the error falls ~4× per doubling.
  EXPECT_LT(fine, exact);
  EXPECT_NEAR((exact - coarse) / (exact - fine), 4.0, 0.6);
}

}  // namespace
}  // namespace hoverlab
