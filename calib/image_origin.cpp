#include "calib/image_origin.h"

#include "core/input_error.h"

namespace hoverlab {

ImageOrigin ParseImageOrigin(const std::string& text, const std::string& key) {
  if (text == "top-left") return ImageOrigin::kTopLeft;
  if (text == "lower-left") return ImageOrigin::kLowerLeft;
  throw InputError(key + ": expected 'top-left' or 'lower-left', found '" + text + "'");
}

DltCamera FlipDltVertically(const DltCamera& camera, int image_height_px) {
  const double h = image_height_px + 1.0;
  DltCamera flipped = camera;
  for (int k = 0; k < 3; ++k) flipped.L[4 + k] = h * camera.L[8 + k] - camera.L[4 + k];
  flipped.L[7] = h - camera.L[7];
  return flipped;
}

double FlipVVertically(double v_px, int image_height_px) { return (image_height_px + 1.0) - v_px; }

void FlipTracksVertically(PointTracks2d* tracks, int camera, int image_height_px) {
  for (int f = 0; f < tracks->num_frames; ++f) {
    for (int p = 0; p < tracks->num_points(); ++p) {
      for (int c = 0; c < tracks->num_cameras; ++c) {
        if (camera >= 0 && c != camera) continue;
        double& v = tracks->at(f, p, c).y();
        v = FlipVVertically(v, image_height_px);
      }
    }
  }
}

}  // namespace hoverlab
