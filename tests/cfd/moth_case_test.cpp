// The "moth" section of a CFD case: the shipped moth cases load and round-trip through the
// effective config, and bad input is refused with the key that is wrong.
#include "sim/cfd/moth_case.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "sim/cfd/case_file.h"
#include "sim/cfd/moth_bodies.h"
#include "sim/model/mass_properties.h"
#include "tests/support/temp_dir.h"

namespace hoverlab::cfd {
namespace {

const std::string kCases = std::string(HOVERLAB_DATA_DIR) + "/cases/";

TEST(MothCaseTest, ShippedMothCasesLoadAndRoundTrip) {
  testing::TempDir dir;
  // Every moth case shipped (data/cases/moth_*.json), so that a new one cannot be left out.
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kCases)) {
    const std::string file = entry.path().filename().string();
    if (file.starts_with("moth_") && entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_GE(names.size(), 16u);  // as shipped on 2026-12-14
  for (const std::string& name : names) {
    const CfdCase c = LoadCfdCase(kCases + name + ".json");
    ASSERT_TRUE(c.moth.has_value()) << name;
    const CfdCase d = LoadCfdCase(dir.Write(name + ".json", CaseToJson(c).dump(2)));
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
  const std::string free = model + ", \"motion\": \"free\", \"controller\": {\"type\": \"idealised\"}";
  EXPECT_NE(LoadWithMoth("{" + free + ", \"dof\": 5}").find("moth.dof"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"dof\": 6}").find("moth.dof"), std::string::npos);  // fixed body
  EXPECT_EQ(LoadWithMoth("{" + free + ", \"dof\": 6}"), "");
  // A steady prescribed motion (the CFD derivatives) has a velocity and a pitch rate; a free moth
  // only a velocity (the hinge's at t = 0); a body held fixed neither.
  EXPECT_NE(LoadWithMoth("{" + model + ", \"velocity_m_s\": [0.01, 0]}").find("moth.velocity_m_s"),
            std::string::npos);
  EXPECT_EQ(LoadWithMoth("{" + free + ", \"velocity_m_s\": [0.12, 0.04]}"), "");
  EXPECT_NE(LoadWithMoth("{" + free + ", \"pitch_rate_rad_s\": 1}").find("moth.pitch_rate_rad_s"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + free + ", \"velocity_m_s\": [0.12]}").find("moth.velocity_m_s"), std::string::npos);
  EXPECT_NE(LoadWithMoth("{" + model + ", \"motion\": \"prescribed\", \"controller\": {\"type\": \"idealised\"}}")
                .find("moth.controller"),
            std::string::npos);
  EXPECT_EQ(LoadWithMoth("{" + model + ", \"motion\": \"prescribed\", \"velocity_m_s\": [0.01, -0.02], "
                         "\"pitch_rate_rad_s\": 0.5}"),
            "");
}

TEST(MothCaseTest, APrescribedMotionRoundTrips) {
  testing::TempDir dir;
  CfdCase c = LoadCfdCase(kCases + "moth_hover_fixed.json");
  c.moth->motion = MothCfdSetup::Motion::kPrescribed;
  c.moth->velocity_m_s = Eigen::Vector2d(0.01, -0.02);
  c.moth->pitch_rate_rad_s = 0.5;
  const CfdCase d = LoadCfdCase(dir.Write("prescribed.json", CaseToJson(c).dump(2)));
  EXPECT_EQ(d.moth->motion, MothCfdSetup::Motion::kPrescribed);
  EXPECT_EQ(d.moth->velocity_m_s, c.moth->velocity_m_s);
  EXPECT_EQ(d.moth->pitch_rate_rad_s, 0.5);
  EXPECT_EQ(CaseToJson(c), CaseToJson(d));
}

// The wings the CFD places are the wings the quasi-steady model flies (sim/flight/quasi_steady.cpp):
// at every phase, a point of the feathering axis and the chord (towards the leading edge) of each
// CFD wing, in the lab, are the quasi-steady strip's point and chord in the stroke-plane frame
// rotated by R(β); so the angle of attack, the stroke direction and the feathering agree at the
// same instant (a sign or frame error in moth_bodies.cpp would show here). Tolerance: the
// velocities are central differences with h = 1e-4 T in both (relative error ≈ 1e-7).
TEST(MothCaseTest, CfdWingsMatchTheQuasiSteadyWingsAtEveryPhase) {
  const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  MothPlacement placement;
  placement.body_pitch_rad = model.body_pitch_rad;
  placement.stroke_plane_rad = model.stroke_plane_rad;
  const Eigen::Matrix3d lab_from_stroke = PitchRotation(model.stroke_plane_rad);
  const double T = model.period_s, h = 1e-4 * T, r = 0.7 * model.wing.length_m;
  double max_alpha_deg = 0;
  for (int k = 0; k < 16; ++k) {
    const double t = T * k / 16;
    const std::vector<RigidMotion> parts = MothPartMotions(model, placement, t);
    for (double side : {1.0, -1.0}) {
      const RigidMotion& wing = parts[side > 0 ? kMothLeftWing : kMothRightWing];
      // The quasi-steady strip in the stroke-plane frame (left wing, mirrored for the right).
      auto strip_point = [&](double s) {
        const WingAxes a = LeftWingAxes(model.kinematics.positional.Value(s, T), model.kinematics.elevation.Value(s, T),
                                        model.kinematics.feathering.Value(s, T));
        Eigen::Vector3d p = Eigen::Vector3d(0, model.wing.root_offset_m, 0) + r * a.span;
        p.y() *= side;
        return p;
      };
      const WingAxes a = LeftWingAxes(model.kinematics.positional.Value(t, T), model.kinematics.elevation.Value(t, T),
                                      model.kinematics.feathering.Value(t, T));
      Eigen::Vector3d chord = a.chord, span = a.span;
      chord.y() *= side;
      span.y() *= side;
      const Eigen::Vector3d v_qs = lab_from_stroke * (strip_point(t + h) - strip_point(t - h)) / (2 * h);
      // The CFD: the wing mesh's span runs along ±y of its part frame, the chord along +x.
      const Eigen::Vector3d x_cfd = wing.ToLab(Eigen::Vector3d(0, side * r, 0));
      EXPECT_LT((x_cfd - lab_from_stroke * strip_point(t)).norm(), 1e-12) << t;
      EXPECT_LT((wing.rotation.col(0) - lab_from_stroke * chord).norm(), 1e-12) << t;
      EXPECT_LT((wing.PointVelocity(x_cfd) - v_qs).norm(), 1e-6) << t;  // m/s, against speeds of metres per second
      // The angle of attack (quasi-steady convention: chord against the velocity normal to the span).
      const Eigen::Vector3d v = v_qs - v_qs.dot(lab_from_stroke * span) * (lab_from_stroke * span);
      const double alpha =
          std::acos(std::clamp(wing.rotation.col(0).dot(v.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
      max_alpha_deg = std::max(max_alpha_deg, std::min(alpha, 180 - alpha));
      if (side > 0)
        std::printf("t/T %.4f: left wing at 0.7 L, angle of attack %.1f deg (chord against motion %.1f)\n", t / T,
                    std::min(alpha, 180 - alpha), alpha);
    }
  }
  EXPECT_GT(max_alpha_deg, 10.0);  // the wings do pitch against their motion
}

}  // namespace
}  // namespace hoverlab::cfd
