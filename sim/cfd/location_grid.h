// The points of one staggered location as a tensor grid: the faces of velocity component c
// (c = 0, 1, 2; face positions along c, centres across) or the cell centres (c = 3). Trilinear
// interpolation among them, for image points (ghost_cells.cpp) and surface probes (surface_forces.cpp).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

struct LocationGrid {
  LocationGrid(const Grid& grid, int c);
  std::vector<double> coord[3];  // increasing; the Array3 of this location has coord[d].size() points along d
  int location = 3;              // c
  int n(int d) const { return static_cast<int>(coord[d].size()); }
  Eigen::Vector3d Point(int i, int j, int k) const { return {coord[0][i], coord[1][j], coord[2][k]}; }
};

struct Stencil {
  int node[8][3];     // (i, j, k) of the eight corners
  double weight[8];   // trilinear weights, summing to one
};

// The eight points around X (clamped into the grid, so a point outside takes the nearest face).
Stencil TrilinearStencil(const LocationGrid& g, const Eigen::Vector3d& x);
// The same from the cells of X found once for all four locations: CELL[d] is the index of the
// last face of axis d at or below x_d (−1 below the first face), as FaceCells gives it. A point
// between faces i and i + 1 lies between centres i − 1 and i, or i and i + 1, so one search
// serves the faces and the centres of an axis.
Stencil TrilinearStencil(const LocationGrid& g, const Eigen::Vector3d& x, const int cell[3]);
// CELL for X from the face coordinates of the four locations' grids (FACES[d] = location d's
// coordinates along d).
void FaceCells(const LocationGrid faces[3], const Eigen::Vector3d& x, int cell[3]);
double Interpolate(const Stencil& s, const Array3& a);

// The index of the last of increasing points C at or below x (−1 below the first), as
// std::upper_bound − 1 gives it, in constant time for the probes' many look-ups: uniform bins no
// wider than half the smallest spacing each hold a guess at most a point or two from the answer.
// Outside the points (and for NaN) it falls back on the binary search.
class AxisLocator {
 public:
  explicit AxisLocator(std::vector<double> c);
  int LastAtOrBelow(double x) const;

 private:
  std::vector<double> c_;
  double inv_bin_ = 0;
  std::vector<int> guess_;  // LastAtOrBelow of each bin's lower end
};

}  // namespace hoverlab::cfd
