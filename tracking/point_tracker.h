// A seeded multi-camera point tracker (DLTdv's autotracker, with the cameras helping each other).
//
// The user digitizes each point in a few frames (a seeds file in xypts format, NaN elsewhere).
// From the first seeded frame the tracker steps forward:
//   1. predict the point in 3D from its last reconstructed positions (constant velocity on the
//      DLT reconstruction) and project the prediction into every camera to centre a search window;
//   2. in each camera find the point: body points (head, abdomen tip) by normalised cross-
//      correlation with a template, refined to sub-pixel by a parabola through the correlation
//      peak; wingtips as the apex of the bright wing silhouette farthest from the body, refined to
//      sub-pixel from the silhouette's grey levels (tracking/wingtip_finder.h);
//   3. triangulate the cameras' candidates (DLT, calib/triangulation.h); while three or more
//      cameras remain and the residual is above max_residual_px or one camera is off by more than
//      twice that, drop the camera whose candidate is farthest from the reprojection; if the
//      residual stays high, or a body point jumps more than max_jump_px from its prediction (two
//      cameras agreeing on the wrong thing along their epipolar line), write NaN rather than guess.
//
// Body templates are never blended from the camera's own matches (that drifts: a template
// re-cut at each match slid along the smooth end of the abdomen). A template is cut only
//   - at a seed, or
//   - at the reprojection of a point reconstructed with a residual of at most
//     acquire_residual_px (the other cameras placing it), for a camera that has no template yet,
//     whose match was just rejected, or whose template two cameras placed and four now agree on,
// and only where the patch is *stable*: the same pixels stability_lag_frames later (earlier at the
// end) still correlate above stable_correlation. The body moves a fraction of a pixel in that time
// and the wings sweep many pixels, so a patch with a wing over the point (a seed clicked on an
// abdomen tip hidden by a wing, say) is refused, and that camera waits for the others to place the
// point where it is visible. Templates are kept in the sub-pixel position of the point they were
// cut at. They are not renewed as the view changes, so a long, large pitch change (17° on the
// shipped trial) wears them: the abdomen tip there is 0.69 mm RMS, against 0.39 mm on the 256-px
// test footage; renewing them from reconstructions was tried and drifted (head 0.21 → 0.33 mm).
// The tracker keeps 2 stability_lag_frames + 1 decoded frames of every camera. Seeds always win
// over tracked positions in their frames. Occlusions (no confident candidate) give NaN there.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calib/dlt.h"
#include "calib/point_tracks.h"
#include "tracking/video_source.h"

namespace hoverlab {

enum class PointKind { kBodyFeature, kWingtip };

struct TrackerOptions {
  int template_half_px = 6;           // templates of (2h+1)² pixels
  int search_half_px = 10;            // search windows of at least (2s+1)² around the prediction
  double min_correlation = 0.8;       // NCC below this is no match
  double stable_correlation = 0.9;    // a template is cut only where the patch stays this alike ...
  int stability_lag_frames = 4;       // ... this many frames later (earlier at the end of the video)
  double max_residual_px = 2.0;       // DLT residual above this rejects a camera
  double acquire_residual_px = 1.0;   // a camera without a template takes one from a point this good
  double max_jump_px = 3.0;           // body points: the reconstruction may leave the prediction by this
  double foreground_threshold = 0.2;  // wing silhouette: grey above background + this × range
  void Check() const;                 // throws InputError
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
                          const TrackerOptions& options, TrackerSummary* summary, const TrackerProgress& progress = {});

}  // namespace hoverlab
