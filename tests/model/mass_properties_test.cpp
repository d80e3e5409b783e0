#include "sim/model/mass_properties.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab {
namespace {

MothModel OneSphere() {
  MothModel m;
  m.total_mass_kg = 1e-3 + 2e-5;
  m.wing.mass_kg = 1e-5;
  m.wing.length_m = 0.04;
  m.wing.mean_chord_m = 0.01;
  m.wing.planform = {{0, 1}, {1, 1}};  // a rectangle
  m.wing.feathering_axis_chords = 0.5;
  m.body_segments = {{"ball", Eigen::Vector2d(-0.01, -0.002), Eigen::Vector3d(0.005, 0.005, 0.005)}};
  m.kinematics.positional = {0, {}, {}};
  m.kinematics.elevation = {0, {}, {}};
  m.kinematics.feathering = {std::numbers::pi / 2, {}, {}};
  return m;
}

TEST(MassPropertiesTest, SphereBodyClosedForm) {
  const MassProperties mp = ComputeMassProperties(OneSphere());
  EXPECT_NEAR(mp.body_com_in_body_m.x(), -0.01, 1e-15);
  // Sliced numerically: the midpoint rule misses a little at the poles; 1e-5 relative.
  EXPECT_NEAR(mp.body_pitch_inertia_kg_m2 / (2.0 / 5.0 * 1e-3 * 0.005 * 0.005), 1.0, 1e-5);
  EXPECT_NEAR(mp.body_density_kg_m3, 1e-3 / (4.0 / 3.0 * std::numbers::pi * 1.25e-7), 1e-3 * mp.body_density_kg_m3);
}

TEST(MassPropertiesTest, StillRectangularWingsClosedForm) {
  // Wings held straight out (φ = ψ = 0) with vertical chords (θ_f = 90°) centred on the span
  // axis: the pair's centre of mass is on the hinge, and its pitch inertia is that of two
  // c-long rods along z: 2 m c²/12 (the span lies along y, which pitch does not see).
  const MassProperties mp = ComputeMassProperties(OneSphere());
  EXPECT_NEAR(mp.wing_pair_com_in_stroke_plane_m.norm(), 0.0, 1e-12);
  EXPECT_NEAR(mp.wing_pair_pitch_inertia_kg_m2, 2 * 1e-5 * 0.01 * 0.01 / 12, 1e-3 * 2 * 1e-5 * 0.01 * 0.01 / 12);
  EXPECT_NEAR(mp.wing_area_m2, 0.04 * 0.01, 1e-12);
  EXPECT_NEAR(mp.r2_over_R, 1 / std::sqrt(3.0), 1e-4);  // a rectangle's second-moment radius
}

TEST(MassPropertiesTest, ShippedMothIsOfTheStudysOrder) {
  const MassProperties mp = ComputeMassProperties(LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca.json"));
  // REFERENCES.md: body pitch inertia ≈ 2.6e-7 kg m² (slender-body estimate, placeholder): within 30 %.
  EXPECT_NEAR(mp.body_pitch_inertia_kg_m2 / 2.6e-7, 1.0, 0.3);
  // Wings ≈ 4 % of the mass and up to ≈ 22 % of the pitch inertia (the study).
  EXPECT_NEAR(mp.wing_pair_mass_kg / 1.6e-3, 0.044, 0.001);
  EXPECT_GT(mp.wing_share_of_pitch_inertia, 0.03);
  EXPECT_LT(mp.wing_share_of_pitch_inertia, 0.22);
  EXPECT_NEAR(mp.r2_over_R, 0.51, 0.01);  // Ellington's hawkmoth r̂₂
  EXPECT_LT(mp.body_com_in_body_m.x(), 0);  // behind the hinge
}

}  // namespace
}  // namespace hoverlab
