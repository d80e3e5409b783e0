#include "tracking/kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/input_error.h"
#include "core/constants.h"
#include "tests/support/synthetic_moth.h"

namespace hoverlab {
namespace {

using testing::MakeSyntheticMoth;
using testing::SyntheticMoth;

KinematicsOptions Options() {
  KinematicsOptions options;
  options.frame_rate_hz = 1000;
  return options;
}

Kinematics Compute(const SyntheticMoth& m, const KinematicsOptions& options = Options()) {
  return ComputeKinematics(m.head, m.abdomen, m.wingtip_left, m.wingtip_right, options);
}

// RMS over the measured wing-averaged half-strokes of (measured − true) β, matching each to the
// true half-stroke whose midpoint is nearest; also the number matched.
std::pair<double, int> StrokePlaneRmsDeg(const Kinematics& k, const SyntheticMoth& m) {
  double sum = 0;
  int count = 0;
  for (const auto& h : k.mean_half_strokes) {
    std::size_t best = 0;
    double best_distance = 1e9;
    for (std::size_t i = 0; i + 1 < m.reversal_times_s.size(); ++i) {
      const double mid = 0.5 * (m.reversal_times_s[i] + m.reversal_times_s[i + 1]);
      if (std::abs(mid - h.mid_s) < best_distance) {
        best_distance = std::abs(mid - h.mid_s);
        best = i;
      }
    }
    EXPECT_LT(best_distance, 0.002) << "a detected half-stroke matches no true one";
    sum += std::pow((h.stroke_plane_rad - m.half_stroke_plane_rad[best]) * kDegPerRad, 2);
    ++count;
  }
  return {count ? std::sqrt(sum / count) : NAN, count};
}

double BodyPitchRmsDeg(const Kinematics& k, const SyntheticMoth& m, std::size_t skip_ends) {
  double sum = 0;
  int count = 0;
  for (std::size_t f = skip_ends; f + skip_ends < k.frames.size(); ++f) {
    sum += std::pow((k.frames[f].body_pitch_rad - m.body_pitch_rad[f]) * kDegPerRad, 2);
    ++count;
  }
  return std::sqrt(sum / count);
}

TEST(KinematicsTest, NoiseFreeAnglesAndReversals) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const Kinematics k = Compute(m);
  EXPECT_NEAR(k.wingbeat_hz, 25.0, 0.01);
  // 10 wingbeats give 20 reversals and 19 complete half-strokes per wing.
  const auto [rms, count] = StrokePlaneRmsDeg(k, m);
  EXPECT_GE(count, 18);
  EXPECT_LT(rms, 0.3);  // the issue's bound without noise
  for (const auto& h : k.mean_half_strokes) EXPECT_EQ(h.wings, 2);
  // Reversal times within 0.3 ms of the truth.
  for (const HalfStroke& h : k.half_strokes) {
    for (double t : {h.start.time_s, h.end.time_s}) {
      double nearest = 1e9;
      for (double truth : m.reversal_times_s) nearest = std::min(nearest, std::abs(truth - t));
      EXPECT_LT(nearest, 0.3e-3);
    }
  }
  // Body pitch within 0.1°; the low-pass filter barely touches a 1.25 Hz pitch oscillation, and
  // its truncated windows make the first and last 16 frames (3σ) less exact.
  EXPECT_LT(BodyPitchRmsDeg(k, m, 16), 0.1);
}

TEST(KinematicsTest, HalfStrokeLabelsFollowTheTipDirection) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const Kinematics k = Compute(m);
  for (const HalfStroke& h : k.half_strokes) {
    // Downstroke: the tip moves anteriorly (+X in the lab).
    const double dx = (h.end.tip_in_calib - h.start.tip_in_calib).x();
    EXPECT_EQ(h.kind == StrokeKind::kDownstroke, dx > 0);
  }
}

TEST(KinematicsTest, NoisyTracksStayWithinTheIssueBounds) {
  // 0.5 mm per coordinate on every point: stroke plane within 1.5° RMS, body pitch within 0.5°.
  const SyntheticMoth clean = MakeSyntheticMoth();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SyntheticMoth m = clean;
    std::mt19937 rng(seed);
    for (auto* track : {&m.head, &m.abdomen, &m.wingtip_left, &m.wingtip_right}) testing::AddNoise(track, 0.5e-3, rng);
    const Kinematics k = Compute(m);
    const auto [rms, count] = StrokePlaneRmsDeg(k, m);
    EXPECT_GE(count, 18) << "seed " << seed;
    EXPECT_LT(rms, 1.5) << "seed " << seed;
    EXPECT_LT(BodyPitchRmsDeg(k, m, 16), 0.5) << "seed " << seed;
    EXPECT_NEAR(k.wingbeat_hz, 25.0, 0.1);
  }
}

TEST(KinematicsTest, ShortGapsAreBridgedAndFlagged) {
  SyntheticMoth m = MakeSyntheticMoth();
  // Three frames across a reversal of the left wing, four elsewhere on the right wing, two of the head.
  const int reversal_frame = static_cast<int>(std::lround(m.reversal_times_s[5] * 1000));
  for (int f = reversal_frame - 1; f <= reversal_frame + 1; ++f) m.wingtip_left[f] = Eigen::Vector3d::Constant(NAN);
  for (int f = 200; f < 204; ++f) m.wingtip_right[f] = Eigen::Vector3d::Constant(NAN);
  m.head[300] = m.head[301] = Eigen::Vector3d::Constant(NAN);
  const Kinematics k = Compute(m);
  EXPECT_EQ(k.gaps_bridged, 3);
  EXPECT_TRUE(k.frames[reversal_frame].flags & kLeftBridged);
  EXPECT_TRUE(k.frames[201].flags & kRightBridged);
  EXPECT_TRUE(k.frames[300].flags & kBodyBridged);
  const auto [rms, count] = StrokePlaneRmsDeg(k, m);
  EXPECT_GE(count, 18);
  EXPECT_LT(rms, 0.3);
  bool some_bridged = false;
  for (const auto& h : k.mean_half_strokes) some_bridged |= h.bridged;
  EXPECT_TRUE(some_bridged);
}

TEST(KinematicsTest, ALongGapEndsTheHalfStrokesAcrossIt) {
  SyntheticMoth m = MakeSyntheticMoth();
  for (int f = 150; f < 180; ++f) m.wingtip_left[f] = Eigen::Vector3d::Constant(NAN);
  const Kinematics k = Compute(m);
  for (const HalfStroke& h : k.half_strokes) {
    if (h.wing != Wing::kLeft) continue;
    EXPECT_FALSE(h.start.time_s < 0.180 && h.end.time_s > 0.150) << "a half-stroke spans the gap";
  }
  // The right wing still covers the gap, so the averaged series has one-wing half-strokes there.
  int one_wing = 0;
  for (const auto& h : k.mean_half_strokes) one_wing += h.wings == 1 ? 1 : 0;
  EXPECT_GE(one_wing, 1);
  EXPECT_LT(StrokePlaneRmsDeg(k, m).first, 0.3);
}

TEST(KinematicsTest, OneWingMissingEntirely) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const Kinematics k = ComputeKinematics(m.head, m.abdomen, m.wingtip_left, {}, Options());
  const auto [rms, count] = StrokePlaneRmsDeg(k, m);
  EXPECT_GE(count, 18);
  EXPECT_LT(rms, 0.3);
  EXPECT_TRUE(std::isnan(k.frames[200].positional_right_rad));
  EXPECT_TRUE(k.frames[200].flags & kOneWing);
}

TEST(KinematicsTest, TiltedAndRotatedCalibrationFrameGivesTheSameAngles) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const Eigen::Matrix3d Q =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()) * Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::Vector3d offset(0.31, -0.12, 0.05);
  SyntheticMoth tilted = m;
  for (auto* track : {&tilted.head, &tilted.abdomen, &tilted.wingtip_left, &tilted.wingtip_right}) {
    for (auto& x : *track) x = Q * x + offset;
  }
  KinematicsOptions options = Options();
  options.up_in_calib = Q * Eigen::Vector3d::UnitZ();
  options.forward_in_calib = Q * Eigen::Vector3d::UnitX();
  const Kinematics a = Compute(m), b = Compute(tilted, options);
  ASSERT_EQ(a.mean_half_strokes.size(), b.mean_half_strokes.size());
  for (std::size_t i = 0; i < a.mean_half_strokes.size(); ++i) {
    EXPECT_NEAR(a.mean_half_strokes[i].stroke_plane_rad, b.mean_half_strokes[i].stroke_plane_rad, 1e-9);
  }
  for (std::size_t f = 0; f < a.frames.size(); f += 7) {
    EXPECT_NEAR(a.frames[f].body_pitch_rad, b.frames[f].body_pitch_rad, 1e-9);
  }
  // Without stating up, the tilted frame gives different (wrong) angles: the test can fail.
  const Kinematics wrong = Compute(tilted);
  EXPECT_GT(std::abs(wrong.frames[100].body_pitch_rad - a.frames[100].body_pitch_rad), 0.05);
}

TEST(KinematicsTest, WingAnglesInTheStrokePlaneFrame) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const Kinematics k = Compute(m);
  ASSERT_TRUE(k.hinge_left.ok);
  EXPECT_NEAR(k.hinge_left.tip_radius, 0.044, 1e-6);
  double worst_phi = 0, worst_elevation = 0;
  int frames = 0;
  for (std::size_t f = 0; f < k.frames.size(); ++f) {
    if (std::isnan(k.frames[f].stroke_plane_rad)) continue;  // before the first / after the last midpoint
    ++frames;
    // The spline's β differs from the true β(t) by the half-stroke chord's own error (≲ 0.05°).
    worst_phi = std::max(worst_phi, std::abs(k.frames[f].positional_left_rad - m.positional_rad[f]) * kDegPerRad);
    worst_elevation = std::max(worst_elevation, std::abs(k.frames[f].elevation_left_rad - m.elevation_rad[f]) * kDegPerRad);
    EXPECT_NEAR(k.frames[f].positional_right_rad, k.frames[f].positional_left_rad, 1e-3);
  }
  EXPECT_GT(frames, 330);
  EXPECT_LT(worst_phi, 0.5);
  EXPECT_LT(worst_elevation, 0.5);
}

TEST(KinematicsTest, BadInputsAreRefused) {
  const SyntheticMoth m = MakeSyntheticMoth();
  const std::vector<Eigen::Vector3d> all_nan(m.head.size(), Eigen::Vector3d::Constant(NAN));
  EXPECT_THROW(ComputeKinematics(m.head, m.abdomen, all_nan, m.wingtip_right, Options()), InputError);
  EXPECT_THROW(ComputeKinematics(all_nan, m.abdomen, m.wingtip_left, m.wingtip_right, Options()), InputError);
  // 30 frames at 1000 fps are less than one 40 ms wingbeat.
  testing::SyntheticMothOptions short_trial;
  short_trial.frames = 30;
  const SyntheticMoth s = MakeSyntheticMoth(short_trial);
  try {
    Compute(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no complete wingbeat in 30 frames"), std::string::npos) << e.what();
  }
  KinematicsOptions no_rate;
  EXPECT_THROW(Compute(m, no_rate), InputError);
}

}  // namespace
}  // namespace hoverlab
