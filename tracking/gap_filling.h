// Short gaps in a 3D track (a wingtip hidden behind the body for a few frames, a missed click)
// are bridged so that reversal detection and filtering see a continuous signal; every bridged
// frame is flagged, and longer gaps stay NaN. A gap of at most max_gap_frames with valid samples
// on both sides is filled by the cubic through the two samples before and the two after it
// (linear where only one sample is on a side).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoverlab {

struct GapFillResult {
  std::vector<Eigen::Vector3d> points;  // bridged; NaN where not
  std::vector<bool> bridged;            // per frame
  int gaps_bridged = 0;
  int frames_missing = 0;  // NaN frames left after bridging
};

GapFillResult BridgeShortGaps(const std::vector<Eigen::Vector3d>& points, int max_gap_frames);

bool IsFinite(const Eigen::Vector3d& x);

}  // namespace hoverlab
