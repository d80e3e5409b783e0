// Synthetic kinematics made by the reduced model itself, for the controller fit's tests and its
// benchmark: body pitch and stroke plane sampled at 1000 fps (the study's frame rate) from a known
// parameter vector, with Gaussian noise on every sample, a few gaps, and the stroke plane missing
// for the first and last half wingbeat as in a real kinematics.csv (no half-stroke midpoint there).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "fitting/controller_fit.h"
#include "fitting/measured_pitch.h"
#include "fitting/pitch_model.h"

namespace hoverlab::testing {

// Case 1 of the study (G_C* = 0.2, G_V* = 0.1, t_C* = 0.1, t_V* = 1) after a 10° tilt.
inline FitVector CaseOneTruth() {
  FitVector p{};
  p[kRateGainStar] = 0.2;
  p[kAngleGainStar] = 0.1;
  p[kRateLatencyStar] = 0.1;
  p[kAngleLatencyStar] = 1.0;
  p[kInitialTiltDeg] = 10;
  p[kPulseWidthWingbeats] = 1;
  return p;
}

// The fit of the issue: the four controller parameters, the initial tilt and the two offsets free.
inline ControllerFitOptions TiltFitOptions() {
  ControllerFitOptions options;
  for (int k : {kRateGainStar, kAngleGainStar, kRateLatencyStar, kAngleLatencyStar, kInitialTiltDeg,
                kBodyPitchOffsetDeg, kStrokePlaneOffsetDeg}) {
    options.free[k] = true;
  }
  return options;
}

// A start away from the truth in every parameter, as a user's scenario would be.
inline FitVector OffStart() {
  FitVector p = CaseOneTruth();
  p[kRateGainStar] = 0.12;
  p[kAngleGainStar] = 0.3;
  p[kRateLatencyStar] = 0.4;
  p[kAngleLatencyStar] = 2.0;
  p[kInitialTiltDeg] = 6;
  return p;
}

inline MeasuredPitch SyntheticPitch(const ReducedModel& model, const FitVector& truth, double wingbeats,
                                    double noise_deg, unsigned seed, bool gaps = true) {
  MeasuredPitch m;
  m.path = "synthetic(seed " + std::to_string(seed) + ")";
  const double rate_hz = 1000;
  const int n = static_cast<int>(std::lround(wingbeats * model.period_s * rate_hz));
  for (int i = 0; i < n; ++i) {
    m.time_s.push_back(i / rate_hz);
    m.line.push_back(i + 2);
  }
  m.body_pitch_rad.assign(n, 0.0);
  m.stroke_plane_rad.assign(n, 0.0);
  SimulatePitch(model, truth.data(), 50, m.time_s, m.body_pitch_rad.data(), m.stroke_plane_rad.data());
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_deg * std::numbers::pi / 180);
  const int half_beat = static_cast<int>(0.5 * model.period_s * rate_hz);
  for (int i = 0; i < n; ++i) {
    m.body_pitch_rad[i] += noise(random);
    m.stroke_plane_rad[i] += noise(random);
    if (i < half_beat || i >= n - half_beat) m.stroke_plane_rad[i] = std::numeric_limits<double>::quiet_NaN();
  }
  if (gaps) {  // three occlusions of 12 frames in body pitch, two of 20 in the stroke plane
    std::uniform_int_distribution<int> at(half_beat, n - half_beat - 21);
    for (int g = 0; g < 3; ++g) {
      const int start = at(random);
      for (int i = start; i < start + 12; ++i) m.body_pitch_rad[i] = std::numeric_limits<double>::quiet_NaN();
    }
    for (int g = 0; g < 2; ++g) {
      const int start = at(random);
      for (int i = start; i < start + 20; ++i) m.stroke_plane_rad[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return m;
}

}  // namespace hoverlab::testing
