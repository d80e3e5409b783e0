// Inside/outside of closed triangulated surfaces for every point of a tensor grid, by ray
// parity: a ray from the point along +x crosses a closed surface an odd number of times when the
// point is inside. All points on one x-line share one ray, so the cost is one intersection per
// (triangle, line its y–z bounding box covers) plus a sort per line; only the lines through the
// surface's bounding box are visited. Lines are nudged by a tiny irrational fraction of the local
// spacing so no ray passes exactly through an edge or a vertex, away from the grid's centre line
// so that a grid symmetric about its centre keeps mirror-image rays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/cfd/location_grid.h"
#include "sim/model/mesh.h"

namespace hoverlab::cfd {

// One flag per point of G, indexed like an Array3 of G's size (ghosts left 0): 1 inside any body.
std::vector<std::uint8_t> TagInside(const LocationGrid& g, const std::vector<TriangleMesh>& bodies);
// The points of G inside MESH, as indices of an Array3 of G's size, in memory order.
std::vector<std::ptrdiff_t> InsidePoints(const LocationGrid& g, const TriangleMesh& mesh);

}  // namespace hoverlab::cfd
