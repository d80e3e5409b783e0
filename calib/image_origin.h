// Image origins. DLTdv8 (our default) puts the origin at the top-left with v down and the centre of
// the top-left pixel at (1,1); DLTdv ≤ 7 and Argus put it at the bottom-left with v up. For an
// image H pixels high with pixel centres at 1..H in both conventions,
//
//   v_top_left = (H + 1) − v_lower_left,
//
// and the DLT coefficients that go with the points change by the same map (DLTdv8's "flip DLT
// coefficients"): with H' = H + 1, L5..L8 become H'(L9, L10, L11, 1) − (L5, L6, L7, L8), the rest
// stay. The map is its own inverse. Flipping points and coefficients together leaves every
// triangulated point and residual unchanged; it matters where pixel positions mean something on
// their own (a lens profile's centre, a pinhole camera's orientation, a rendered image).
#pragma once

#include <string>

#include "calib/dlt.h"
#include "calib/point_tracks.h"

namespace hoverlab {

enum class ImageOrigin { kTopLeft, kLowerLeft };

// Parses "top-left" or "lower-left"; throws InputError naming KEY otherwise.
ImageOrigin ParseImageOrigin(const std::string& text, const std::string& key);

DltCamera FlipDltVertically(const DltCamera& camera, int image_height_px);
double FlipVVertically(double v_px, int image_height_px);
// Flips camera C's points (all cameras when CAMERA < 0) in place.
void FlipTracksVertically(PointTracks2d* tracks, int camera, int image_height_px);

}  // namespace hoverlab
