#include "tracking/point_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib/dltdv_files.h"
#include "calib/reconstruction.h"
#include "sim/render/synthetic_trial.h"
#include "tests/support/temp_dir.h"
#include "tracking/kinematics.h"
#include "tracking/kinematics_files.h"

namespace hoverlab {
namespace {

const MothModel& Model() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

// 160 frames (4 wingbeats) of a moth drifting and pitching slowly, filmed at 1000 fps by the six
// cameras at 256 × 256 with sensor noise and MP4 compression, like `hoverlab synth` writes.
struct TrackedTrial {
  testing::TempDir dir;
  std::vector<DltCamera> cameras;
  PointTracks3d truth;
  PointTracks2d tracked;
  TrackerSummary summary;
};

const TrackedTrial& Trial() {
  static TrackedTrial* trial = [] {
    auto* t = new TrackedTrial;
    SyntheticTrialTruth truth;
    truth.pose = [](double time) {
      return MothPose{Eigen::Vector3d(0.01 * time, 0, 0.005 * std::sin(2 * std::numbers::pi * 2 * time)),
                      Model().body_pitch_rad + 0.15 * std::sin(2 * std::numbers::pi * 1.5 * time),
                      Model().stroke_plane_rad + 0.5 * time, time};
    };
    SyntheticTrialOptions options;
    options.frames = 160;
    const std::string trial_dir = t->dir.File("trial");
    WriteSyntheticTrial(Model(), truth, options, trial_dir);
    t->cameras = ReadDltCoefficients(trial_dir + "/calibration/coefs.csv");
    t->truth = ReadXyzpts(trial_dir + "/truth/xyzpts.csv");
    // Seeds: the digitized points of the first frame only.
    const PointTracks2d digitized = ReadXypts(trial_dir + "/points/xypts.csv");
    PointTracks2d seeds = digitized;
    seeds.Resize(digitized.num_frames);
    for (int p = 0; p < 4; ++p)
      for (int c = 0; c < 6; ++c) seeds.at(0, p, c) = digitized.at(0, p, c);
    std::vector<std::unique_ptr<VideoSource>> owned;
    std::vector<VideoSource*> videos;
    for (int c = 1; c <= 6; ++c) {
      owned.push_back(OpenVideo(trial_dir + "/videos/cam" + std::to_string(c) + ".mp4"));
      videos.push_back(owned.back().get());
    }
    t->tracked =
        TrackPoints(videos, t->cameras, seeds,
                    {PointKind::kBodyFeature, PointKind::kBodyFeature, PointKind::kWingtip, PointKind::kWingtip},
                    TrackerOptions{}, &t->summary);
    return t;
  }();
  return *trial;
}

// The bounds are the issue's: 0.5 mm RMS for head and abdomen tip, 1 mm for wingtips away from
// reversals, body pitch within 1° and stroke plane within 2° of the truth. Measured on this
// footage: head 0.21 mm, abdomen tip 0.39 mm, wingtips 0.77 and 0.81 mm, body pitch 0.43° RMS,
// stroke plane ≤ 0.3° off. Before the tracker refused templates cut where a wing covers the seed
// (here frame 0, a stroke reversal, hides the abdomen tip in cameras 1–4: their templates showed
// the wing's edge and matched 4–6 px along the abdomen), kept each seed's sub-pixel position in its
// template, stopped blending templates from its own matches (drift) and placed wingtips by the
// silhouette's cap moments instead of the centroid of its outermost pixels (0.46 mm inside the
// tip), the same footage gave 0.36, 1.46, 1.00 and 1.03 mm and 1.14°.
// RMS 3D error of POINT over the frames KEEP accepts where it was reconstructed; N gets their count.
template <typename Keep>
double RmsError(const PointTracks3d& xyz, const PointTracks3d& truth, int point, Keep keep, int* n) {
  double sum = 0;
  *n = 0;
  for (int f = 0; f < xyz.num_frames; ++f) {
    const Eigen::Vector3d x = xyz.x_in_lab[xyz.index(f, point)];
    if (!keep(f) || !x.allFinite()) continue;
    sum += (x - truth.x_in_lab[truth.index(f, point)]).squaredNorm();
    ++*n;
  }
  return std::sqrt(sum / *n);
}

TEST(PointTrackerTest, BodyPointsWithinHalfAMillimetreRms) {
  const TrackedTrial& t = Trial();
  const PointTracks3d xyz = Reconstruct(t.cameras, t.tracked);
  for (int p = 0; p < 2; ++p) {
    int n = 0;
    const double rms = RmsError(
        xyz, t.truth, p, [](int) { return true; }, &n);
    EXPECT_GT(n, 150) << xyz.point_names[p];       // tracked nearly throughout
    EXPECT_LT(rms, 0.5e-3) << xyz.point_names[p];  // the bound; measured 0.21 and 0.39 mm
  }
}

TEST(PointTrackerTest, EveryCameraFollowsTheBodyPointsWithinAPixel) {
  // Each camera's own track, against the truth projected into it: a camera whose template shows
  // something else (a wing over the seed) is off by several pixels while the others, agreeing,
  // hide it in the 3D error. Measured: at most 0.68 px RMS (abdomen tip, front cameras); the
  // wing-covered seed templates were 4–6 px off in cameras 1 and 2.
  const TrackedTrial& t = Trial();
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 6; ++c) {
      double sum = 0;
      int n = 0;
      for (int f = 1; f < t.tracked.num_frames; ++f) {  // frame 0 holds the seeds
        const Eigen::Vector2d uv = t.tracked.at(f, p, c);
        if (!uv.allFinite()) continue;
        sum += (uv - t.cameras[c].Project(t.truth.x_in_lab[t.truth.index(f, p)])).squaredNorm();
        ++n;
      }
      EXPECT_GT(n, 80) << t.tracked.point_names[p] << " camera " << c + 1;  // wings hide them in the rest
      EXPECT_LT(std::sqrt(sum / n), 1.0) << t.tracked.point_names[p] << " camera " << c + 1;
    }
}

TEST(PointTrackerTest, WingtipsWithinAMillimetreRmsAwayFromReversals) {
  const TrackedTrial& t = Trial();
  const PointTracks3d xyz = Reconstruct(t.cameras, t.tracked);
  // Reversals of φ = φ̄ − Φ cos(ωt) at t = kT/2; skip ±3 ms around them (the tip slows and the
  // wing turns edge-on there, where blur and foreshortening hide the tip).
  const auto away_from_reversals = [](int f) {
    const double phase = std::fmod(f * 1e-3, Model().period_s / 2);
    return phase >= 0.003 && phase <= Model().period_s / 2 - 0.003;
  };
  for (int p = 2; p < 4; ++p) {
    int n = 0;
    const double rms = RmsError(xyz, t.truth, p, away_from_reversals, &n);
    EXPECT_GT(n, 90) << xyz.point_names[p];
    EXPECT_LT(rms, 1.0e-3) << xyz.point_names[p];  // the bound; measured 0.77 and 0.81 mm
  }
}

TEST(PointTrackerTest, KinematicsOfTheTrackedPointsMatchTheTruth) {
  const TrackedTrial& t = Trial();
  const PointTracks3d xyz = Reconstruct(t.cameras, t.tracked);
  KinematicsOptions options;
  options.frame_rate_hz = 1000;
  const Kinematics measured =
      ComputeKinematics(PointTrack(xyz, 0), PointTrack(xyz, 1), PointTrack(xyz, 2), PointTrack(xyz, 3), options);
  const Kinematics truth = ComputeKinematics(PointTrack(t.truth, 0), PointTrack(t.truth, 1), PointTrack(t.truth, 2),
                                             PointTrack(t.truth, 3), options);
  const double deg = 180 / std::numbers::pi;
  double pitch = 0;
  int n = 0;
  for (std::size_t f = 20; f + 20 < truth.frames.size(); ++f) {
    if (!std::isfinite(measured.frames[f].body_pitch_rad)) continue;
    pitch += std::pow((measured.frames[f].body_pitch_rad - truth.frames[f].body_pitch_rad) * deg, 2);
    ++n;
  }
  EXPECT_LT(std::sqrt(pitch / n), 1.0);  // the bound; measured 0.43°
  ASSERT_GE(measured.mean_half_strokes.size(), 4u);
  for (const auto& h : measured.mean_half_strokes) {
    const auto& g = *std::min_element(
        truth.mean_half_strokes.begin(), truth.mean_half_strokes.end(),
        [&](const auto& a, const auto& b) { return std::abs(a.mid_s - h.mid_s) < std::abs(b.mid_s - h.mid_s); });
    EXPECT_NEAR(h.stroke_plane_rad * deg, g.stroke_plane_rad * deg, 2.0);  // the bound; measured ≤ 0.3°
  }
}

}  // namespace
}  // namespace hoverlab
