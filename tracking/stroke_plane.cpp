#include "tracking/stroke_plane.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoverlab {

double StrokePlaneAngle(const Eigen::Vector3d& tip_start_in_lab, const Eigen::Vector3d& tip_end_in_lab) {
  Eigen::Vector3d v = tip_end_in_lab - tip_start_in_lab;
  if (v.x() < 0) v = -v;  // point anteriorly
  return std::asin(std::clamp(v.z() / v.norm(), -1.0, 1.0));
}

std::vector<MeanHalfStroke> AverageWings(const std::vector<HalfStroke>& left, const std::vector<HalfStroke>& right,
                                         const Eigen::Matrix3d& lab_from_calib, double period_s) {
  auto single = [&](const HalfStroke& h) {
    MeanHalfStroke m;
    m.kind = h.kind;
    m.start_s = h.start.time_s;
    m.end_s = h.end.time_s;
    m.mid_s = h.mid_s();
    m.stroke_plane_rad = StrokePlaneAngle(lab_from_calib * h.start.tip_in_calib, lab_from_calib * h.end.tip_in_calib);
    m.wings = 1;
    m.bridged = h.start.bridged || h.end.bridged;
    return m;
  };
  std::vector<MeanHalfStroke> result;
  std::vector<bool> right_used(right.size(), false);
  for (const HalfStroke& l : left) {
    MeanHalfStroke m = single(l);
    std::size_t best = right.size();
    double best_distance = 0.25 * period_s;
    for (std::size_t j = 0; j < right.size(); ++j) {
      const double distance = std::abs(right[j].mid_s() - l.mid_s());
      if (!right_used[j] && right[j].kind == l.kind && distance < best_distance) {
        best = j;
        best_distance = distance;
      }
    }
    if (best < right.size()) {
      right_used[best] = true;
      const MeanHalfStroke r = single(right[best]);
      m.start_s = 0.5 * (m.start_s + r.start_s);
      m.end_s = 0.5 * (m.end_s + r.end_s);
      m.mid_s = 0.5 * (m.mid_s + r.mid_s);
      m.stroke_plane_rad = 0.5 * (m.stroke_plane_rad + r.stroke_plane_rad);
      m.wings = 2;
      m.bridged = m.bridged || r.bridged;
    }
    result.push_back(m);
  }
  for (std::size_t j = 0; j < right.size(); ++j) {
    if (!right_used[j]) result.push_back(single(right[j]));
  }
  std::sort(result.begin(), result.end(), [](const MeanHalfStroke& a, const MeanHalfStroke& b) { return a.mid_s < b.mid_s; });
  return result;
}

StrokePlaneSpline::StrokePlaneSpline(const std::vector<MeanHalfStroke>& half_strokes) {
  for (const auto& h : half_strokes) {
    if (!times_.empty() && !(h.mid_s > times_.back())) continue;  // GSL needs increasing abscissae
    times_.push_back(h.mid_s);
    angles_.push_back(h.stroke_plane_rad);
  }
  if (times_.size() < 2) {
    times_.clear();
    angles_.clear();
    return;
  }
  const gsl_interp_type* type = times_.size() >= 3 ? gsl_interp_cspline : gsl_interp_linear;
  interp_.reset(gsl_interp_alloc(type, times_.size()), &gsl_interp_free);
  gsl_interp_init(interp_.get(), times_.data(), angles_.data(), times_.size());
}

double StrokePlaneSpline::operator()(double time_s) const {
  if (times_.empty() || time_s < times_.front() || time_s > times_.back()) return std::numeric_limits<double>::quiet_NaN();
  return gsl_interp_eval(interp_.get(), times_.data(), angles_.data(), time_s, nullptr);
}

}  // namespace hoverlab
