#include "calib/frame_offsets.h"

#include <cassert>
#include <cmath>

#include "calib/dlt.h"

namespace hoverlab {

PointTracks2d ApplySubframeOffsets(const PointTracks2d& tracks, const std::vector<std::vector<double>>& offsets) {
  assert(static_cast<int>(offsets.size()) == tracks.num_frames);
  PointTracks2d shifted = tracks;
  for (int f = 0; f < tracks.num_frames; ++f) {
    for (int c = 0; c < tracks.num_cameras; ++c) {
      const double o = offsets[f][c];
      const double s = o - std::floor(o);
      if (s == 0) continue;
      for (int p = 0; p < tracks.num_points(); ++p) {
        const Eigen::Vector2d& here = tracks.at(f, p, c);
        if (!Seen(here)) continue;
        if (f + 1 < tracks.num_frames && Seen(tracks.at(f + 1, p, c))) {
          shifted.at(f, p, c) = (1 - s) * here + s * tracks.at(f + 1, p, c);
        } else if (f > 0 && Seen(tracks.at(f - 1, p, c))) {
          shifted.at(f, p, c) = here + s * (here - tracks.at(f - 1, p, c));
        }
      }
    }
  }
  return shifted;
}

}  // namespace hoverlab
