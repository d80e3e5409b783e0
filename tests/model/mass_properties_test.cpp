#include "sim/model/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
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


// The full tensors of the 6DoF moth. A sphere body: (2/5) m r² on the diagonal. Straight
// rectangular wings with vertical chords (as above), roots at ±y_r: each a plate spanning
// y ∈ [y_r, y_r + L], z ∈ [−c/2, c/2], so I_xx = 2m (y_r² + y_r L + L²/3 + c²/12),
// I_zz = 2m (y_r² + y_r L + L²/3), I_yy = 2m c²/12; midpoint-rule tolerances as above.
TEST(MassPropertiesTest, InertiaTensorsClosedForm) {
  MothModel moth = OneSphere();
  moth.wing.root_offset_m = 0.004;
  const MassProperties mp = ComputeMassProperties(moth);
  const double I_ball = 2.0 / 5.0 * 1e-3 * 0.005 * 0.005;
  const Eigen::Matrix3d& I_b = mp.body_inertia_in_body_kg_m2;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(I_b(d, d) / I_ball, 1.0, 1e-5) << d;
  EXPECT_LT((I_b - I_b.diagonal().asDiagonal().toDenseMatrix()).norm(), 1e-12 * I_ball);
  const double m = 1e-5, L = 0.04, c = 0.01, y_r = 0.004, span_part = y_r * y_r + y_r * L + L * L / 3;
  const Eigen::Matrix3d& I_w = mp.wing_pair_inertia_in_stroke_plane_kg_m2;
  EXPECT_NEAR(I_w(0, 0) / (2 * m * (span_part + c * c / 12)), 1.0, 1e-4);
  EXPECT_NEAR(I_w(2, 2) / (2 * m * span_part), 1.0, 1e-4);
  EXPECT_NEAR(I_w(1, 1) / (2 * m * c * c / 12), 1.0, 1e-3);
  EXPECT_LT(std::abs(I_w(0, 2)), 1e-12 * I_w(0, 0));  // the chords are centred on the span axis
}

// The shipped moth: the tensors' pitch entries are the reduced model's I_b and I_w (the same
// integrals summed in another order: round-off), the mirror symmetry zeroes the xy and yz
// products, and each tensor is a physical one (positive, triangle inequalities).
TEST(MassPropertiesTest, InertiaTensorsContainThePitchInertias) {
  const MassProperties mp = ComputeMassProperties(LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json"));
  for (const auto& [I, pitch] : {std::pair{mp.body_inertia_in_body_kg_m2, mp.body_pitch_inertia_kg_m2},
                                 std::pair{mp.wing_pair_inertia_in_stroke_plane_kg_m2, mp.wing_pair_pitch_inertia_kg_m2}}) {
    EXPECT_NEAR(I(1, 1), pitch, 1e-12 * pitch);
    EXPECT_LT(std::abs(I(0, 1)) + std::abs(I(1, 2)), 1e-14 * I.trace());
    EXPECT_LT((I - I.transpose()).norm(), 1e-15 * I.trace());
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    EXPECT_GT(principal.minCoeff(), 0);
    EXPECT_LE(principal.maxCoeff(), principal.sum() - principal.maxCoeff());
    std::printf("principal moments %.4g %.4g %.4g kg m^2 (pitch %.4g)\n", principal[0], principal[1], principal[2],
                pitch);
  }
  // A slender body: rolling is much easier than pitching or yawing.
  EXPECT_LT(mp.body_inertia_in_body_kg_m2(0, 0), 0.5 * mp.body_inertia_in_body_kg_m2(1, 1));
}

TEST(MassPropertiesTest, AModelsOwnWingPitchInertiaReplacesThePlatesAndScalesTheirTensor) {
  MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  const MassProperties own = ComputeMassProperties(model);
  model.wing.pair_pitch_inertia_kg_m2 = 16 * own.wing_pair_pitch_inertia_kg_m2;
  const MassProperties given = ComputeMassProperties(model);
  EXPECT_EQ(given.wing_pair_pitch_inertia_kg_m2, model.wing.pair_pitch_inertia_kg_m2);
  EXPECT_NEAR((given.wing_pair_inertia_in_stroke_plane_kg_m2 - 16 * own.wing_pair_inertia_in_stroke_plane_kg_m2).norm(),
              0, 1e-15 * given.wing_pair_inertia_in_stroke_plane_kg_m2.norm());
  // Masses and centres are the plates' still; the whole moth's inertia takes the new I_w.
  EXPECT_EQ(given.wing_pair_mass_kg, own.wing_pair_mass_kg);
  EXPECT_EQ(given.wing_pair_com_in_stroke_plane_m, own.wing_pair_com_in_stroke_plane_m);
  EXPECT_NEAR(given.total_pitch_inertia_kg_m2 - own.total_pitch_inertia_kg_m2, 15 * own.wing_pair_pitch_inertia_kg_m2,
              1e-12 * given.total_pitch_inertia_kg_m2);
}

TEST(MassPropertiesTest, TheShippedHeavyHingeMothIsTheCfdMothWithSixteenTimesItsWingPitchInertia) {
  // data/moth/manduca_cfd64_heavy_hinge.json, the experiment of data/cases/PROVENANCE.md.
  const std::string dir = std::string(HOVERLAB_DATA_DIR) + "/moth/";
  const MothModel cfd64 = LoadMothModel(dir + "manduca_cfd64.json");
  MothModel heavy = LoadMothModel(dir + "manduca_cfd64_heavy_hinge.json");
  EXPECT_NEAR(ComputeMassProperties(heavy).wing_pair_pitch_inertia_kg_m2,
              16 * ComputeMassProperties(cfd64).wing_pair_pitch_inertia_kg_m2,
              1e-12 * heavy.wing.pair_pitch_inertia_kg_m2);
  heavy.wing.pair_pitch_inertia_kg_m2 = 0;  // nothing else differs but the name
  heavy.name = cfd64.name;
  heavy.path = cfd64.path;
  EXPECT_EQ(MothModelToJson(heavy), MothModelToJson(cfd64));
}

}  // namespace
}  // namespace hoverlab
