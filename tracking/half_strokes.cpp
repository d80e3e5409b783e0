#include "tracking/half_strokes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/dense_solvers.h"
#include "core/input_error.h"
#include "tracking/gap_filling.h"

namespace hoverlab {
namespace {


// Least-squares quadratic through (k − center, y_k) for k in [center − w, center + w] where
// finite; returns false with fewer than 5 samples.
bool FitQuadratic(const std::vector<double>& y, int center, int w, Eigen::Vector3d* coefficients) {
  Eigen::MatrixXd A(2 * w + 1, 3);
  Eigen::VectorXd b(2 * w + 1);
  int rows = 0;
  for (int k = center - w; k <= center + w; ++k) {
    if (k < 0 || k >= static_cast<int>(y.size()) || !std::isfinite(y[k])) continue;
    const double x = k - center;
    A.row(rows) << 1.0, x, x * x;
    b(rows) = y[k];
    ++rows;
  }
  if (rows < 5) return false;
  *coefficients = LeastSquares(A.topRows(rows), b.head(rows)).x;
  return true;
}

}  // namespace

const char* WingName(Wing wing) { return wing == Wing::kLeft ? "left" : "right"; }
const char* StrokeKindName(StrokeKind kind) { return kind == StrokeKind::kDownstroke ? "downstroke" : "upstroke"; }

void HalfStrokeOptions::Check() const {
  if (!(hysteresis_fraction > 0 && hysteresis_fraction < 1)) {
    throw InputError("hysteresis_fraction: expected a number in (0, 1)");
  }
  if (fit_half_window_frames < 0) throw InputError("fit_half_window_frames: expected 0 (automatic) or more");
}

WingStrokes DetectHalfStrokes(Wing wing, const std::vector<Eigen::Vector3d>& tip, const std::vector<bool>& bridged,
                              const std::vector<Eigen::Vector3d>& body_centre, const Eigen::Vector3d& body_axis_hint,
                              double frame_rate_hz, const HalfStrokeOptions& options) {
  options.Check();
  WingStrokes strokes;
  strokes.wing = wing;
  strokes.wingbeat_hz = kNan;
  const int n = static_cast<int>(tip.size());

  // The stroke direction: first principal axis of the tip relative to the body.
  std::vector<Eigen::Vector3d> relative(n, Eigen::Vector3d::Constant(kNan));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int valid = 0;
  for (int k = 0; k < n; ++k) {
    if (IsFinite(tip[k]) && IsFinite(body_centre[k])) {
      relative[k] = tip[k] - body_centre[k];
      mean += relative[k];
      ++valid;
    }
  }
  if (valid < 10) return strokes;
  mean /= valid;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& r : relative) {
    if (IsFinite(r)) scatter += (r - mean) * (r - mean).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Vector3d e1 = eig.eigenvectors().col(2);
  if (e1.dot(body_axis_hint) < 0) e1 = -e1;
  strokes.stroke_direction_in_calib = e1;

  std::vector<double> s(n, kNan);
  std::vector<double> finite_s;
  for (int k = 0; k < n; ++k) {
    if (IsFinite(relative[k])) {
      s[k] = (relative[k] - mean).dot(e1);
      finite_s.push_back(s[k]);
    }
  }
  // Half amplitude from the 5th and 95th percentiles, robust to outliers.
  std::sort(finite_s.begin(), finite_s.end());
  const double p05 = finite_s[finite_s.size() / 20], p95 = finite_s[finite_s.size() * 19 / 20];
  const double h = options.hysteresis_fraction * 0.5 * (p95 - p05);

  // Lobes: stretches between hysteresis transitions. Each holds one extremum. A NaN frame ends
  // the stretch, so no lobe spans a gap.
  struct Lobe {
    int first, last;  // frames, inclusive
    bool positive;
    bool complete;  // entered and left through the thresholds, not through a gap or an end
  };
  std::vector<Lobe> lobes;
  int state = 0;  // +1 above h, −1 below −h, 0 unknown (start, or after a gap)
  int lobe_start = 0;
  bool entered_at_threshold = false;
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(s[k])) {
      if (state != 0) lobes.push_back({lobe_start, k - 1, state > 0, false});
      state = 0;
      continue;
    }
    const int now = s[k] > h ? 1 : (s[k] < -h ? -1 : state);
    if (now != state) {
      if (state != 0) lobes.push_back({lobe_start, k - 1, state > 0, entered_at_threshold});
      entered_at_threshold = state != 0;  // from the opposite threshold, not from a gap or the start
      lobe_start = k;
      state = now;
    }
  }
  if (state != 0) lobes.push_back({lobe_start, n - 1, state > 0, false});

  // Reversals inside complete lobes; then the period, then the sub-frame refinement.
  std::vector<int> peak_frames;
  std::vector<bool> peak_anterior;
  for (const Lobe& lobe : lobes) {
    if (!lobe.complete) continue;
    int best = lobe.first;
    for (int k = lobe.first; k <= lobe.last; ++k) {
      if (lobe.positive ? s[k] > s[best] : s[k] < s[best]) best = k;
    }
    peak_frames.push_back(best);
    peak_anterior.push_back(lobe.positive);
  }
  // A provisional period from whole frames sets the fit window; the reported frequency comes from
  // the refined reversal times below.
  const double frames_per_beat =
      peak_frames.size() >= 3
          ? 2.0 * (peak_frames.back() - peak_frames.front()) / static_cast<double>(peak_frames.size() - 1)
          : 40.0;
  const int w = options.fit_half_window_frames > 0
                    ? options.fit_half_window_frames
                    : std::max(2, static_cast<int>(std::lround(frames_per_beat / 12.0)));

  std::vector<double> coordinate[3];
  for (int axis = 0; axis < 3; ++axis) {
    coordinate[axis].assign(n, kNan);
    for (int k = 0; k < n; ++k) coordinate[axis][k] = tip[k][axis];
  }
  std::vector<int> reversal_frame;
  for (std::size_t i = 0; i < peak_frames.size(); ++i) {
    const int center = peak_frames[i];
    Eigen::Vector3d q;
    if (!FitQuadratic(s, center, w, &q)) continue;
    double offset = 0;  // vertex of the parabola, in frames from CENTER
    if (peak_anterior[i] ? q(2) < 0 : q(2) > 0) offset = std::clamp(-q(1) / (2 * q(2)), -1.0, 1.0);
    Reversal reversal;
    reversal.time_s = (center + offset) / frame_rate_hz;
    reversal.anterior = peak_anterior[i];
    bool ok = true;
    for (int axis = 0; axis < 3 && ok; ++axis) {
      Eigen::Vector3d c;
      ok = FitQuadratic(coordinate[axis], center, w, &c);
      reversal.tip_in_calib[axis] = c(0) + offset * (c(1) + offset * c(2));
    }
    if (!ok) continue;
    for (int k = std::max(0, center - w); k <= std::min(n - 1, center + w); ++k) reversal.bridged |= bridged[k];
    strokes.reversals.push_back(reversal);
    reversal_frame.push_back(center);
  }

  if (strokes.reversals.size() >= 3) {
    strokes.wingbeat_hz = static_cast<double>(strokes.reversals.size() - 1) /
                          (2.0 * (strokes.reversals.back().time_s - strokes.reversals.front().time_s));
  }

  // Half-strokes: consecutive reversals of opposite kind with no NaN frame between them and a
  // duration within a factor 1.6 of the median (so a missed reversal does not make a long one).
  std::vector<double> durations;
  for (std::size_t i = 1; i < strokes.reversals.size(); ++i) {
    durations.push_back(strokes.reversals[i].time_s - strokes.reversals[i - 1].time_s);
  }
  if (durations.empty()) return strokes;
  std::vector<double> sorted = durations;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 1; i < strokes.reversals.size(); ++i) {
    const Reversal& a = strokes.reversals[i - 1];
    const Reversal& b = strokes.reversals[i];
    if (a.anterior == b.anterior) continue;
    if (durations[i - 1] > 1.6 * median || durations[i - 1] < median / 1.6) continue;
    bool unbroken = true;
    for (int k = reversal_frame[i - 1]; k <= reversal_frame[i]; ++k) unbroken &= std::isfinite(s[k]);
    if (!unbroken) continue;
    HalfStroke half;
    half.wing = wing;
    half.kind = b.anterior ? StrokeKind::kDownstroke : StrokeKind::kUpstroke;
    half.start = a;
    half.end = b;
    strokes.half_strokes.push_back(half);
  }
  return strokes;
}

}  // namespace hoverlab
