// Simple closed test bodies for the immersed boundary.
#pragma once

#include <Eigen/Core>

#include "sim/model/mesh.h"

namespace hoverlab::cfd {

// A sphere of RADIUS about CENTER: an icosahedron subdivided SUBDIVISIONS times, vertices pushed to
// the sphere; 20·4^s triangles, counter-clockwise seen from outside.
TriangleMesh Icosphere(const Eigen::Vector3d& center_m, double radius_m, int subdivisions);

}  // namespace hoverlab::cfd
