// The CFD derivatives (sim/cfd/cfd_derivatives.h) on the tiny moth case of tests/data (24³ cells,
// 80 steps per wingbeat; plumbing, not physics): the prescribed motion is placed exactly and the
// parts' walls move with it, the trim run is the fixed-body hover flow, and the perturbed motion
// is the stroke-plane velocity carried into the lab.
#include "sim/cfd/cfd_derivatives.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "sim/cfd/moth_flow.h"

namespace hoverlab::cfd {
namespace {

const MothModel& Trimmed() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

// The tiny case with its moth held fixed in the hover posture (the derivatives' reference state).
CfdCase TinyHoverCase() {
  CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/../tests/data/moth_tiny_case.json");
  c.moth->motion = MothCfdSetup::Motion::kFixed;
  c.moth->controller = {};
  c.moth->initial_tilt_deg = 0;
  c.moth->hinge_m = Eigen::Vector3d(0.002, 0, -0.001);
  return c;
}

TEST(CfdDerivativesTest, PerturbedMotionIsTheStrokePlaneVelocityInTheLab) {
  const CfdCase c = TinyHoverCase();
  const MothCfdSetup s = PerturbedMothSetup(*c.moth, Trimmed(), BodyMotion{0.03, -0.02, 0.5});
  EXPECT_EQ(s.motion, MothCfdSetup::Motion::kPrescribed);
  EXPECT_EQ(s.hinge_m, c.moth->hinge_m);
  // Back into the stroke-plane frame as the flight dynamics do (two_body_dynamics.h):
  // u = cos θ_w v_x + sin θ_w v_z, w = −sin θ_w v_x + cos θ_w v_z; round-off only.
  const double cw = std::cos(Trimmed().stroke_plane_rad), sw = std::sin(Trimmed().stroke_plane_rad);
  EXPECT_NEAR(cw * s.velocity_m_s.x() + sw * s.velocity_m_s.y(), 0.03, 1e-17);
  EXPECT_NEAR(-sw * s.velocity_m_s.x() + cw * s.velocity_m_s.y(), -0.02, 1e-17);
  EXPECT_DOUBLE_EQ(s.pitch_rate_rad_s, 0.5);
  CfdDerivativeOptions one_wingbeat;
  one_wingbeat.wingbeats = 1;
  EXPECT_THROW(one_wingbeat.Check(), InputError);
  CfdDerivativeOptions no_step;
  no_step.delta_q_rad_s = -0.01;
  EXPECT_THROW(no_step.Check(), InputError);
  CfdDerivativeOptions negative;
  negative.developed_wingbeats = -1;
  EXPECT_THROW(negative.Check(), InputError);
}

// A motion that starts at t₀ (a run continued from a developed flow) starts there from the hover
// posture: at t₀ + τ it is where a motion from t = 0 is at τ, to round-off of the sums.
TEST(CfdDerivativesTest, AMotionStartingLaterStartsFromTheHoverPosture) {
  const CfdCase c = TinyHoverCase();
  MothCfdSetup from_zero = PerturbedMothSetup(*c.moth, Trimmed(), BodyMotion{0.3, -0.1, 3.0});
  MothCfdSetup later = from_zero;
  later.motion_start_s = 0.04;
  const MothPlacement at_start = PrescribedPlacement(Trimmed(), later, 0.04);
  EXPECT_EQ(at_start.hinge_m, c.moth->hinge_m);
  EXPECT_EQ(at_start.body_pitch_rad, Trimmed().body_pitch_rad);
  EXPECT_EQ(at_start.stroke_plane_rad, Trimmed().stroke_plane_rad);
  const double tau = 3 * c.options.dt_s;
  const MothPlacement a = PrescribedPlacement(Trimmed(), later, 0.04 + tau);
  const MothPlacement b = PrescribedPlacement(Trimmed(), from_zero, tau);
  EXPECT_LT((a.hinge_m - b.hinge_m).norm(), 1e-17);
  EXPECT_NEAR(a.body_pitch_rad, b.body_pitch_rad, 1e-15);
  EXPECT_NEAR(a.stroke_plane_rad, b.stroke_plane_rad, 1e-15);
  EXPECT_EQ(a.hinge_velocity_m_s, b.hinge_velocity_m_s);
  EXPECT_EQ(a.body_pitch_rate_rad_s, b.body_pitch_rate_rad_s);
}

// The hover flow continued from its state after one wingbeat, in the zero motion, is the
// uninterrupted hover flow's second wingbeat bit for bit (MothFlow::Resume): the developed runs
// of CfdDerivatives see the flow the trim run made.
TEST(CfdDerivativesTest, ARunFromTheDevelopedFlowContinuesItBitForBit) {
  const CfdCase c = TinyHoverCase();
  FlowState developed;
  const CfdCycleMean first = RunCfdCycleMean(c, Trimmed(), BodyMotion{}, 1, nullptr, &developed);
  ASSERT_TRUE(first.finite);
  EXPECT_EQ(developed.step, 80);
  const CfdCycleMean continued = RunCfdCycleMean(c, Trimmed(), BodyMotion{}, 1, &developed);
  const CfdCycleMean uninterrupted = RunCfdCycleMean(c, Trimmed(), BodyMotion{}, 2);
  ASSERT_TRUE(continued.finite && uninterrupted.finite);
  EXPECT_EQ(continued.steps, 80);
  EXPECT_EQ(continued.wings, uninterrupted.wings);
  EXPECT_EQ(continued.body, uninterrupted.body);
  EXPECT_NE(continued.wings, first.wings);  // a different wingbeat's mean
  // A perturbed run from the same state starts moving there: after its 80 steps the hinge is
  // 80 dt of its velocity from where the trim holds it, and its mean differs from the trim's.
  const CfdCycleMean faster = RunCfdCycleMean(c, Trimmed(), BodyMotion{0.3, 0, 0}, 1, &developed);
  ASSERT_TRUE(faster.finite);
  const MothCfdSetup moving = PerturbedMothSetup(*c.moth, Trimmed(), BodyMotion{0.3, 0, 0});
  const Eigen::Vector2d v = moving.velocity_m_s;
  const Eigen::Vector3d travelled = faster.end_placement.hinge_m - c.moth->hinge_m;
  EXPECT_LT((travelled - 80 * c.options.dt_s * Eigen::Vector3d(v.x(), 0, v.y())).norm(), 1e-15);
  EXPECT_GT((faster.wings - continued.wings).head<2>().norm(), 1e-7);
}

TEST(CfdDerivativesTest, PrescribedMotionPlacesTheMothExactlyAndItsWallsMoveWithIt) {
  const CfdCase c = TinyHoverCase();
  const Eigen::Vector2d v(0.4, -0.3);  // m/s, lab (x, z): large, so that a missing term shows
  const double q = 2.0;                // rad/s
  MothCfdSetup setup = *c.moth;
  setup.motion = MothCfdSetup::Motion::kPrescribed;
  setup.velocity_m_s = v;
  setup.pitch_rate_rad_s = q;
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, Trimmed(), setup);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();
  for (int n = 0; n < 3; ++n) flow.Step();
  const double t = 3 * c.options.dt_s;
  const MothPlacement& p = flow.placement();
  // x0 + v t and θ0 + q t, to round-off of the sums.
  EXPECT_NEAR(p.hinge_m.x(), 0.002 + v.x() * t, 1e-16);
  EXPECT_NEAR(p.hinge_m.z(), -0.001 + v.y() * t, 1e-16);
  EXPECT_NEAR(p.body_pitch_rad, Trimmed().body_pitch_rad + q * t, 1e-15);
  EXPECT_NEAR(p.stroke_plane_rad, Trimmed().stroke_plane_rad + q * t, 1e-15);
  EXPECT_EQ(p.hinge_velocity_m_s, v);
  EXPECT_EQ(p.body_pitch_rate_rad_s, q);
  EXPECT_EQ(p.stroke_plane_rate_rad_s, q);
  EXPECT_EQ(p.hinge_acceleration_m_s2, Eigen::Vector2d::Zero());
  // The walls' velocities are the motion's: every part moves as the same placement at rest plus
  // v + ω × (x − hinge), ω = −q ŷ (nose-up pitch is a rotation by −θ about y); rigid motions
  // compose linearly, so this holds to round-off (velocities of a few m/s, 1e-12 m/s).
  MothPlacement at_rest = p;
  at_rest.hinge_velocity_m_s.setZero();
  at_rest.body_pitch_rate_rad_s = at_rest.stroke_plane_rate_rad_s = 0;
  const std::vector<RigidMotion> rest = MothPartMotions(Trimmed(), at_rest, t);
  const std::vector<RigidMotion>& moving = flow.bodies().motions();
  ASSERT_EQ(moving.size(), 3u);
  const Eigen::Vector3d omega(0, -q, 0), v3(v.x(), 0, v.y());
  for (int part = 0; part < 3; ++part) {
    for (const Eigen::Vector3d& x : flow.bodies().surfaces_in_lab()[part].vertices) {
      const Eigen::Vector3d expected = rest[part].PointVelocity(x) + v3 + omega.cross(x - p.hinge_m);
      EXPECT_LT((moving[part].PointVelocity(x) - expected).norm(), 1e-12) << "part " << part;
    }
  }
}

TEST(CfdDerivativesTest, TheTrimRunIsTheFixedBodyHoverFlow) {
  const CfdCase c = TinyHoverCase();
  const CfdCycleMean trim = RunCfdCycleMean(c, Trimmed(), BodyMotion{}, 1);
  ASSERT_TRUE(trim.finite);
  EXPECT_EQ(trim.steps, 80);
  // The case's own fixed moth, run the way `hoverlab cfd` runs it, averaged by hand.
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, Trimmed(), *c.moth);
  SetInitialCondition(c, grid, &flow.solver().state());
  flow.Start();
  Eigen::Vector3d wings = Eigen::Vector3d::Zero();
  for (int n = 0; n < 80; ++n) {
    const MothStepRecord r = flow.Step();
    const Eigen::Vector3d f = r.parts[kMothLeftWing].force_N + r.parts[kMothRightWing].force_N;
    wings += Eigen::Vector3d(f.x(), f.z(), r.loads.wing_moment_Nm) / 80;
  }
  // Into the stroke-plane frame of the hover posture, F_s = R(θ_w0)ᵀ F.
  const double cw = std::cos(Trimmed().stroke_plane_rad), sw = std::sin(Trimmed().stroke_plane_rad);
  const Eigen::Vector3d expected(cw * wings.x() + sw * wings.y(), -sw * wings.x() + cw * wings.y(), wings.z());
  // The same steps on the same code path: equal but for the order of OpenMP's sums and of the
  // averaging (1e-9 of the force).
  const double scale = expected.head<2>().norm();
  EXPECT_GT(scale, 1e-4);  // N: the wings do carry a load
  EXPECT_NEAR(trim.wings.x(), expected.x(), 1e-9 * scale);
  EXPECT_NEAR(trim.wings.y(), expected.y(), 1e-9 * scale);
  EXPECT_NEAR(trim.wings.z(), expected.z(), 1e-9 * scale * Trimmed().wing.length_m);
  EXPECT_TRUE(trim.body.allFinite());
}

}  // namespace
}  // namespace hoverlab::cfd
