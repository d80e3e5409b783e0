// The closest point of a triangle to a point (Ericson 2005, "Real-Time Collision Detection",
// §5.1.5: Voronoi regions of the vertices, edges and face), and of a set of meshes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/model/mesh.h"

namespace hoverlab::cfd {

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);
// Over every triangle of BODIES (triangles whose bounding box is farther than the best so far
// are skipped).
Eigen::Vector3d ClosestPointOnSurfaces(const Eigen::Vector3d& p, const std::vector<TriangleMesh>& bodies);

}  // namespace hoverlab::cfd
