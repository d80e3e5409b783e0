// Isosurfaces of CFD fields for figures: vorticity magnitude or the Q-criterion of a velocity
// field on a rectilinear grid, and the surface where a scalar crosses a level.
//
// The surface is extracted by marching tetrahedra (the marching-cubes family without its 256-case
// table and its ambiguous faces): each grid cell is split into six tetrahedra along its main
// diagonal, and each tetrahedron whose corners straddle the level contributes one or two
// triangles with vertices interpolated linearly on its edges. Neighbouring cells split their
// shared faces the same way, so the surface is closed wherever it does not leave the grid.
//
// Q = ½(‖Ω‖² − ‖S‖²) with S and Ω the symmetric and antisymmetric parts of ∇u (Hunt, Wray & Moin
// 1988): positive where rotation dominates strain, i.e. in vortex cores.
#pragma once

#include <vector>

#include "sim/model/mesh.h"

namespace hoverlab {

// A scalar at the nodes of a rectilinear grid: value(i, j, k) = values[(k·ny + j)·nx + i].
struct RectilinearScalar {
  std::vector<double> x, y, z;  // node coordinates, increasing
  std::vector<double> values;
  double at(std::size_t i, std::size_t j, std::size_t k) const { return values[(k * y.size() + j) * x.size() + i]; }
};

TriangleMesh Isosurface(const RectilinearScalar& field, double level);

// Q and |ω| from node velocities on the same grid (central differences inside, one-sided at the
// edges). U, V, W share X, Y, Z.
RectilinearScalar QCriterion(const RectilinearScalar& u, const RectilinearScalar& v, const RectilinearScalar& w);
RectilinearScalar VorticityMagnitude(const RectilinearScalar& u, const RectilinearScalar& v, const RectilinearScalar& w);

}  // namespace hoverlab
