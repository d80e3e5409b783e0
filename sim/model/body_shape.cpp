#include "sim/model/body_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoverlab {

std::optional<BodySection> BodySectionAt(const MothModel& model, double x) {
  std::optional<BodySection> widest;
  double widest_area = 0;
  for (const auto& s : model.body_segments) {
    const double u = (x - s.center_in_body_m.x()) / s.semi_axes_m.x();
    if (std::abs(u) > 1) continue;
    const double scale = std::sqrt(1 - u * u);
    const double area = s.semi_axes_m.y() * s.semi_axes_m.z() * scale * scale;
    if (!widest || area > widest_area) {
      widest = BodySection{s.center_in_body_m.y(), s.semi_axes_m.y() * scale, s.semi_axes_m.z() * scale};
      widest_area = area;
    }
  }
  return widest;
}

std::pair<double, double> BodyExtent(const MothModel& model) {
  double tail = std::numeric_limits<double>::infinity(), nose = -tail;
  for (const auto& s : model.body_segments) {
    tail = std::min(tail, s.center_in_body_m.x() - s.semi_axes_m.x());
    nose = std::max(nose, s.center_in_body_m.x() + s.semi_axes_m.x());
  }
  return {tail, nose};
}

}  // namespace hoverlab
