#include "sim/cfd/ghost_cells.h"

#include "sim/cfd/location_grid.h"
#include "sim/cfd/ray_parity.h"

namespace hoverlab::cfd {

GhostCells::GhostCells(const Grid& grid, const std::vector<TriangleMesh>& bodies)
    : bodies_(grid, bodies), cell_solid_(TagInside(LocationGrid(grid, 3), bodies)) {
  // Each body at rest in its own frame, which is the lab's.
  bodies_.Place(std::vector<RigidMotion>(bodies.size()), nullptr);
}

void GhostCells::ImposeVelocity(Array3 vel[3]) const { bodies_.ImposeVelocity(vel); }

long GhostCells::solid_count(int c) const {
  long n = 0;
  for (auto s : solid(c)) n += s;
  return n;
}

}  // namespace hoverlab::cfd
