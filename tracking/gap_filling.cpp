#include "tracking/gap_filling.h"

#include <cmath>

namespace hoverlab {

bool IsFinite(const Eigen::Vector3d& x) { return std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z()); }

GapFillResult BridgeShortGaps(const std::vector<Eigen::Vector3d>& points, int max_gap_frames) {
  GapFillResult result{points, std::vector<bool>(points.size(), false), 0, 0};
  const int n = static_cast<int>(points.size());
  int k = 0;
  while (k < n) {
    if (IsFinite(points[k])) {
      ++k;
      continue;
    }
    int end = k;  // one past the gap
    while (end < n && !IsFinite(points[end])) ++end;
    const int length = end - k;
    if (k > 0 && end < n && length <= max_gap_frames) {
      // Knots: up to two valid samples on each side of the gap.
      std::vector<int> knots;
      if (k >= 2 && IsFinite(points[k - 2])) knots.push_back(k - 2);
      knots.push_back(k - 1);
      knots.push_back(end);
      if (end + 1 < n && IsFinite(points[end + 1])) knots.push_back(end + 1);
      for (int f = k; f < end; ++f) {
        Eigen::Vector3d value = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < knots.size(); ++i) {  // Lagrange form
          double weight = 1;
          for (std::size_t j = 0; j < knots.size(); ++j) {
            if (j != i) weight *= static_cast<double>(f - knots[j]) / static_cast<double>(knots[i] - knots[j]);
          }
          value += weight * points[knots[i]];
        }
        result.points[f] = value;
        result.bridged[f] = true;
      }
      ++result.gaps_bridged;
    } else {
      result.frames_missing += length;
    }
    k = end;
  }
  return result;
}

}  // namespace hoverlab
