#include "sim/cfd/ghost_cells.h"

#include "sim/cfd/closest_point.h"
#include "sim/cfd/location_grid.h"
#include "sim/cfd/ray_parity.h"

namespace hoverlab::cfd {

GhostCells::GhostCells(const Grid& grid, const std::vector<TriangleMesh>& bodies) {
  for (int c = 0; c < 4; ++c) {
    const LocationGrid g(grid, c);
    const Array3 shape(g.n(0), g.n(1), g.n(2));
    Location& loc = location_[c];
    loc.solid = TagInside(g, bodies);
    for (int k = 0; k < g.n(2); ++k)
      for (int j = 0; j < g.n(1); ++j)
        for (int i = 0; i < g.n(0); ++i) {
          const std::ptrdiff_t p = shape.index(i, j, k);
          if (!loc.solid[p]) continue;
          bool ghost = false;
          const int idx[3] = {i, j, k};
          for (int d = 0; d < 3 && !ghost; ++d)
            for (int side = -1; side <= 1 && !ghost; side += 2) {
              const int q = idx[d] + side;
              if (q < 0 || q >= g.n(d)) continue;
              ghost = !loc.solid[p + side * shape.stride(d)];
            }
          if (!ghost) {
            loc.deep.push_back(p);
            continue;
          }
          // Image point: the mirror of the ghost point in the surface.
          const Eigen::Vector3d gp = g.Point(i, j, k);
          const Eigen::Vector3d bi = ClosestPointOnSurfaces(gp, bodies);
          const Stencil s = TrilinearStencil(g, 2 * bi - gp);
          Ghost gh;
          gh.index = p;
          for (int m = 0; m < 8; ++m) {
            gh.nodes[m] = shape.index(s.node[m][0], s.node[m][1], s.node[m][2]);
            gh.weights[m] = s.weight[m];
          }
          loc.ghosts.push_back(gh);
        }
    // Nodes deep in the solid carry the body velocity (zero): drop their weight.
    std::vector<std::uint8_t> is_deep(loc.solid.size(), 0);
    for (std::ptrdiff_t p : loc.deep) is_deep[p] = 1;
    for (Ghost& gh : loc.ghosts)
      for (int m = 0; m < 8; ++m)
        if (is_deep[gh.nodes[m]]) gh.weights[m] = 0;
    std::vector<ImagePointRow> rows;
    for (const Ghost& gh : loc.ghosts) rows.push_back(GhostRow(gh.index, gh.nodes, gh.weights, 0));
    loc.system = ImagePointSystem(std::move(rows));
  }
}

void GhostCells::ImposeVelocity(Array3 vel[3]) const {
  for (int c = 0; c < 3; ++c) {
    const Location& loc = location_[c];
    double* v = vel[c].data();
    for (std::ptrdiff_t p : loc.deep) v[p] = 0;
    loc.system.Solve(v);
  }
}

long GhostCells::solid_count(int c) const {
  long n = 0;
  for (auto s : location_[c].solid) n += s;
  return n;
}

}  // namespace hoverlab::cfd
