// Surface meshes of the moth model, for the renderer and the CFD:
// - the body: the envelope solid of body_shape.h in the body frame (origin at the hinge, x_b to the
//   head, z_b dorsal), stations clustered towards nose and tail (cosine spacing) × rings;
// - a wing: a thin plate of the model's planform and thickness in the wing frame (origin at the
//   wing root on the feathering axis, span along +y, chord along x with the leading edge at
//   +x̂₀ c(r), plate normal z). Renderer and CFD place it by the wing's pose (mass_properties.h
//   LeftWingAxes: y → span, x → chord, z → span × chord); the right wing is its mirror image.
// Both are closed and outward-oriented.
#pragma once

#include "sim/model/mesh.h"
#include "sim/model/moth_model.h"

namespace hoverlab {

TriangleMesh BodyMesh(const MothModel& model, int stations = 60, int ring = 36);
// EDGE_SEGMENTS 0: square leading and trailing edges; n > 0: half-round edges of n segments.
TriangleMesh WingMesh(const MothModel& model, int stations = 60, int edge_segments = 0);

}  // namespace hoverlab
