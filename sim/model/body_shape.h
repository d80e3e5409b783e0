// The body's surface: one closed solid, the envelope of the model's ellipsoid segments. At each
// station x along the body axis the cross-section is the ellipse of the segment that is widest
// there (semi-axes b s, c s about (x, z_c), s = √(1 − ((x − x_c)/a)²)), so overlapping segments
// (head into thorax, thorax into abdomen) merge into a single watertight shape whose volume is
// counted once. The mass properties and the mesh are both taken from this solid.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "sim/model/moth_model.h"

namespace hoverlab {

struct BodySection {
  double center_z_m = 0;
  double half_width_m = 0;   // along y_b
  double half_height_m = 0;  // along z_b
};

// The cross-section at X_M (body frame, from the hinge); empty outside the body.
std::optional<BodySection> BodySectionAt(const MothModel& model, double x_m);
// The body's extent along x_b: [tail, nose].
std::pair<double, double> BodyExtent(const MothModel& model);

}  // namespace hoverlab
