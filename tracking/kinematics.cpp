#include "tracking/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/input_error.h"
#include "tracking/gap_filling.h"
#include "tracking/lab_frame.h"
#include "tracking/smoothing.h"

namespace hoverlab {
namespace {


bool AnyFinite(const std::vector<Eigen::Vector3d>& track) {
  for (const auto& x : track) {
    if (IsFinite(x)) return true;
  }
  return false;
}

std::vector<Eigen::Vector3d> Rotate(const Eigen::Matrix3d& R, const std::vector<Eigen::Vector3d>& track) {
  std::vector<Eigen::Vector3d> out(track.size());
  for (std::size_t k = 0; k < track.size(); ++k) out[k] = R * track[k];
  return out;
}

}  // namespace

void KinematicsOptions::Check() const {
  if (!(frame_rate_hz > 0) || !std::isfinite(frame_rate_hz)) {
    throw InputError("frame_rate_hz: expected a positive frame rate in frames per second");
  }
  if (!up_in_calib.allFinite() || !(up_in_calib.norm() > 0)) throw InputError("up: expected a non-zero vector");
  if (forward_in_calib && !forward_in_calib->allFinite()) throw InputError("forward: expected a finite vector");
  if (max_gap_frames < 0) throw InputError("max_gap_frames: expected 0 or more");
  if (!std::isfinite(body_cutoff_hz)) throw InputError("body_cutoff_hz: expected a number");
  half_strokes.Check();
}

Kinematics ComputeKinematics(const std::vector<Eigen::Vector3d>& head, const std::vector<Eigen::Vector3d>& abdomen,
                             const std::vector<Eigen::Vector3d>& wingtip_left,
                             const std::vector<Eigen::Vector3d>& wingtip_right, const KinematicsOptions& options) {
  options.Check();
  const std::size_t n = head.size();
  if (!AnyFinite(head)) throw InputError("head: no frame has a finite position");
  if (!AnyFinite(abdomen)) throw InputError("abdomen: no frame has a finite position");
  if (wingtip_left.empty() && wingtip_right.empty()) throw InputError("need at least one wingtip track");
  if (!wingtip_left.empty() && !AnyFinite(wingtip_left)) {
    throw InputError("wingtip_left: every frame is NaN; leave the left wingtip out to analyse one wing");
  }
  if (!wingtip_right.empty() && !AnyFinite(wingtip_right)) {
    throw InputError("wingtip_right: every frame is NaN; leave the right wingtip out to analyse one wing");
  }
  const double fs = options.frame_rate_hz;
  Kinematics result;

  // 1. Short gaps.
  const GapFillResult head_filled = BridgeShortGaps(head, options.max_gap_frames);
  const GapFillResult abdomen_filled = BridgeShortGaps(abdomen, options.max_gap_frames);
  const GapFillResult empty_fill{{}, {}, 0, 0};
  const GapFillResult left_filled = wingtip_left.empty() ? empty_fill : BridgeShortGaps(wingtip_left, options.max_gap_frames);
  const GapFillResult right_filled =
      wingtip_right.empty() ? empty_fill : BridgeShortGaps(wingtip_right, options.max_gap_frames);
  result.gaps_bridged = head_filled.gaps_bridged + abdomen_filled.gaps_bridged + left_filled.gaps_bridged +
                        right_filled.gaps_bridged;

  // 2. Half-strokes, in calibration coordinates (they need no lab frame).
  std::vector<Eigen::Vector3d> centre(n);
  Eigen::Vector3d axis_hint = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    centre[k] = 0.5 * (head_filled.points[k] + abdomen_filled.points[k]);
    const Eigen::Vector3d axis = head_filled.points[k] - abdomen_filled.points[k];
    if (IsFinite(axis)) axis_hint += axis.normalized();
  }
  WingStrokes left, right;
  if (!wingtip_left.empty()) {
    left = DetectHalfStrokes(Wing::kLeft, left_filled.points, left_filled.bridged, centre, axis_hint, fs,
                             options.half_strokes);
  }
  if (!wingtip_right.empty()) {
    right = DetectHalfStrokes(Wing::kRight, right_filled.points, right_filled.bridged, centre, axis_hint, fs,
                              options.half_strokes);
  }
  double frequency_sum = 0;
  int frequency_count = 0;
  for (const WingStrokes* w : {&left, &right}) {
    if (std::isfinite(w->wingbeat_hz) && w->wingbeat_hz > 0 && !w->half_strokes.empty()) {
      frequency_sum += w->wingbeat_hz;
      ++frequency_count;
    }
  }
  if (frequency_count == 0) {
    throw InputError("found no complete wingbeat in " + std::to_string(n) + " frames (" +
                     std::to_string(1000.0 * static_cast<double>(n) / fs) +
                     " ms); a wingtip must pass through at least three stroke reversals");
  }
  result.wingbeat_hz = frequency_sum / frequency_count;
  const double period_s = 1.0 / result.wingbeat_hz;

  // 3. The lab frame; by default forward is the body's heading over the first wingbeat.
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  if (options.forward_in_calib) {
    forward = *options.forward_in_calib;
  } else {
    std::size_t first = 0;
    while (first < n && !IsFinite(head_filled.points[first] - abdomen_filled.points[first])) ++first;
    const std::size_t last = std::min(n, first + static_cast<std::size_t>(std::ceil(fs * period_s)));
    for (std::size_t k = first; k < last; ++k) {
      const Eigen::Vector3d axis = head_filled.points[k] - abdomen_filled.points[k];
      if (IsFinite(axis)) forward += axis.normalized();
    }
  }
  result.lab_from_calib = LabFromCalib(options.up_in_calib, forward);
  const Eigen::Matrix3d& R = result.lab_from_calib;

  // 4. Body pitch from the low-passed body points.
  result.body_cutoff_hz = options.body_cutoff_hz < 0 ? result.wingbeat_hz : options.body_cutoff_hz;
  const auto head_lab = Rotate(R, LowPassGaussian(head_filled.points, result.body_cutoff_hz, fs));
  const auto abdomen_lab = Rotate(R, LowPassGaussian(abdomen_filled.points, result.body_cutoff_hz, fs));

  // 5. Half-strokes in time order, the wing average and the spline.
  for (const WingStrokes* w : {&left, &right}) {
    result.half_strokes.insert(result.half_strokes.end(), w->half_strokes.begin(), w->half_strokes.end());
  }
  std::sort(result.half_strokes.begin(), result.half_strokes.end(),
            [](const HalfStroke& a, const HalfStroke& b) { return a.mid_s() < b.mid_s(); });
  for (const HalfStroke& h : result.half_strokes) {
    result.half_stroke_plane_rad.push_back(StrokePlaneAngle(R * h.start.tip_in_calib, R * h.end.tip_in_calib));
  }
  result.mean_half_strokes = AverageWings(left.half_strokes, right.half_strokes, R, period_s);
  const StrokePlaneSpline spline(result.mean_half_strokes);
  if (!wingtip_left.empty() && left.half_strokes.empty()) {
    result.warnings.push_back("wingtip_left: no complete half-stroke found; the stroke plane uses the right wing only");
  }
  if (!wingtip_right.empty() && right.half_strokes.empty()) {
    result.warnings.push_back("wingtip_right: no complete half-stroke found; the stroke plane uses the left wing only");
  }

  // 6. Hinges and wing angles.
  std::vector<Eigen::Vector3d> left_lab, right_lab;
  if (!wingtip_left.empty()) {
    left_lab = Rotate(R, left_filled.points);
    result.hinge_left = FitHinge(left_lab, abdomen_lab, head_lab);
  }
  if (!wingtip_right.empty()) {
    right_lab = Rotate(R, right_filled.points);
    result.hinge_right = FitHinge(right_lab, abdomen_lab, head_lab);
  }

  result.frames.resize(n);
  std::size_t stroke_index = 0;
  for (std::size_t k = 0; k < n; ++k) {
    KinematicsFrame& frame = result.frames[k];
    frame.time_s = static_cast<double>(k) / fs;
    const Eigen::Vector3d axis = head_lab[k] - abdomen_lab[k];
    frame.body_pitch_rad = IsFinite(axis) ? std::asin(std::clamp(axis.z() / axis.norm(), -1.0, 1.0)) : kNan;
    frame.stroke_plane_rad = spline(frame.time_s);
    if (head_filled.bridged[k] || abdomen_filled.bridged[k]) frame.flags |= kBodyBridged;
    if (!left_filled.bridged.empty() && left_filled.bridged[k]) frame.flags |= kLeftBridged;
    if (!right_filled.bridged.empty() && right_filled.bridged[k]) frame.flags |= kRightBridged;
    if (!IsFinite(axis)) frame.flags |= kBodyMissing;
    if (std::isnan(frame.stroke_plane_rad)) frame.flags |= kStrokePlaneOutside;
    while (stroke_index + 1 < result.mean_half_strokes.size() &&
           result.mean_half_strokes[stroke_index].end_s < frame.time_s) {
      ++stroke_index;
    }
    if (!result.mean_half_strokes.empty() && result.mean_half_strokes[stroke_index].wings == 1) frame.flags |= kOneWing;

    auto angles = [&](const std::vector<Eigen::Vector3d>& tip, const HingeFit& hinge, double side) {
      if (tip.empty() || !hinge.ok || !IsFinite(tip[k]) || !IsFinite(axis) || std::isnan(frame.stroke_plane_rad)) {
        return WingAngles{kNan, kNan};
      }
      const Eigen::Vector3d hinge_in_lab = abdomen_lab[k] + BodyFromLab(axis).transpose() * hinge.hinge_in_body;
      return ComputeWingAngles(tip[k], hinge_in_lab, frame.stroke_plane_rad, side);
    };
    const WingAngles l = angles(left_lab, result.hinge_left, +1.0);
    const WingAngles r = angles(right_lab, result.hinge_right, -1.0);
    frame.positional_left_rad = l.positional_rad;
    frame.elevation_left_rad = l.elevation_rad;
    frame.positional_right_rad = r.positional_rad;
    frame.elevation_right_rad = r.elevation_rad;
  }
  return result;
}

}  // namespace hoverlab
