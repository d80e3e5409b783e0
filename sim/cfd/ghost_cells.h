// Stationary immersed bodies by the sharp-interface ghost-cell method (Mittal et al. 2008,
// J Comput Phys 227:4825, §2.2). For each velocity component, the grid points of that component
// are tagged fluid or solid by ray parity against the closed body surfaces (ray_parity.h); a
// solid point with a fluid neighbour along any axis is a ghost point. Each ghost point GP gets its
// closest surface point BI (the body intercept) and the image point IP = GP + 2(BI − GP) in the
// fluid. The ghost value makes the linear profile through GP and IP meet the boundary value at BI:
//   u_GP = 2 u_BI − u_IP,   u_IP trilinear in the eight points of that component around IP,
// where a neighbour that is itself a ghost is an unknown of the same small linear system
// (image_point_system.h, solved to its tolerance) and a neighbour deeper in the solid takes the
// body velocity. Points deeper in the solid are set to the body velocity (zero).
// It is MovingGhostCells (moving_body.h) placed once at rest, so fixed and moving bodies share one
// implementation: the same owner of a point inside several bodies (the one whose surface is
// nearest) and the same mean equations at ties.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"
#include "sim/cfd/image_point_system.h"
#include "sim/cfd/moving_body.h"
#include "sim/model/mesh.h"

namespace hoverlab::cfd {

class GhostCells {
 public:
  GhostCells(const Grid& grid, const std::vector<TriangleMesh>& bodies);

  // Sets the ghost and solid velocities of every component (bodies at rest).
  void ImposeVelocity(Array3 vel[3]) const;
  // Solid flag of cell centres (component 3) or of the faces of velocity component c, indexed
  // like the Array3 of that location.
  const std::vector<std::uint8_t>& solid(int c) const { return c == 3 ? cell_solid_ : bodies_.solid(c); }
  long ghost_count(int c) const { return bodies_.ghost_count(c); }
  long solid_count(int c) const;
  // The ghost equations of velocity component c (for checks).
  const ImagePointSystem& ghost_system(int c) const { return bodies_.ghost_system(c); }

 private:
  MovingGhostCells bodies_;
  std::vector<std::uint8_t> cell_solid_;  // of the cell centres
};

}  // namespace hoverlab::cfd
