// A seeded multi-camera point tracker (DLTdv's autotracker, with the cameras helping each other).
//
// The user digitizes each point in a few frames (a seeds file in xypts format, NaN elsewhere).
// From the first seeded frame the tracker steps forward (and from the last seeded frame back):
//   1. predict the point in 3D from its last reconstructed positions (constant velocity, a
//      Kalman-like α-β predictor on the DLT reconstruction), and project the prediction into every
//      camera to centre a search window there;
//   2. in each camera find the point: body points (head, abdomen tip) by normalised cross-
//      correlation with a template cut at the seed and refreshed from confident matches, refined
//      to sub-pixel by a parabola through the correlation peak; wingtips as the extreme of the
//      bright wing silhouette away from the body, refined by the intensity-weighted centroid of
//      the farthest band;
//   3. triangulate the cameras' candidates (DLT, calib/triangulation.h); while the residual is
//      above max_residual_px and three or more cameras remain, drop the camera whose candidate is
//      farthest from the reprojection; if it stays high, write NaN rather than guess.
// Seeds always win over tracked positions in their frames. Occlusions (no confident candidate)
// give NaN in that camera.
#pragma once

#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "calib/dlt.h"
#include "calib/point_tracks.h"
#include "tracking/video_source.h"

namespace hoverlab {

enum class PointKind { kBodyFeature, kWingtip };

struct TrackerOptions {
  int template_half_px = 6;         // templates of (2h+1)² pixels
  int search_half_px = 10;          // search windows of at least (2s+1)² around the prediction
  double min_correlation = 0.6;     // NCC below this is no match
  double template_refresh = 0.2;    // weight of the current match blended into the template each frame
  double anchor_correlation = 0.97; // the seed's template overrides the refreshed one above this NCC
  double max_residual_px = 2.0;     // DLT residual above this rejects a camera
  double foreground_threshold = 0.2;  // wing silhouette: grey above background + this × range
  void Check() const;               // throws InputError
};

struct TrackerSummary {
  int frames = 0;
  std::vector<int> reconstructed_frames;  // per point
  std::vector<int> rejected_candidates;   // per point, cameras dropped for residual
};

using TrackerProgress = std::function<void(int done, int total)>;

// SEEDS: the user's points (its names and camera count define the output). KINDS: per point.
// VIDEOS: one per camera, all at least as long as SEEDS.
PointTracks2d TrackPoints(const std::vector<VideoSource*>& videos, const std::vector<DltCamera>& cameras,
                          const PointTracks2d& seeds, const std::vector<PointKind>& kinds,
                          const TrackerOptions& options, TrackerSummary* summary,
                          const TrackerProgress& progress = {});

}  // namespace hoverlab
