// Per-camera frame offsets (DLTdv's offsets file). Row k of an xypts file holds, for camera c, the
// point digitized in that camera's video frame k + o_c: the integer part of o_c has already been
// applied when digitizing. A fractional part s = o_c − ⌊o_c⌋ ∈ [0, 1) means camera c's samples sit
// s frames away from the reference camera's, and DLTdv8 interpolates camera c's own track to the
// reference time before triangulating:
//
//   p(k) ← (1 − s) p[k] + s p[k+1]           when rows k and k+1 are both digitized,
//   p(k) ← p[k] + s (p[k] − p[k−1])          when only k−1 and k are (linear extrapolation),
//   p(k) ← p[k]                              when neither neighbour is,
//
// and a row that is missing stays missing. Offsets may differ from frame to frame (one row each).
#pragma once

#include <vector>

#include "calib/point_tracks.h"

namespace hoverlab {

// OFFSETS[frame][camera] in frames (see ReadFrameOffsets). Returns the subframe-interpolated
// tracks; integer offsets leave the tracks unchanged.
PointTracks2d ApplySubframeOffsets(const PointTracks2d& tracks, const std::vector<std::vector<double>>& offsets);

}  // namespace hoverlab
