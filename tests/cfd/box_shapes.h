// Shapes the immersed-boundary tests share: the uniform grid on [−1, 1]³ and a closed box mesh.
#pragma once

#include <Eigen/Core>

#include "sim/cfd/boundary.h"
#include "sim/cfd/grid.h"
#include "sim/model/mesh.h"

namespace hoverlab::cfd {

// N cells per axis on [−1, 1]³, walls all round.
inline Grid Box(int n) {
  Grid g;
  for (int d = 0; d < 3; ++d) g.axis[d] = Axis(AxisSpec{-1, 1, n, false, {}}, "axis");
  return g;
}

// N cells per axis on [−half, half]³, periodic all round (the coupled-sphere tests).
inline Grid PeriodicCube(double half_m, int n) {
  Grid g;
  for (int d = 0; d < 3; ++d) g.axis[d] = Axis(AxisSpec{-half_m, half_m, n, true, {}}, "axis");
  return g;
}
inline Boundaries PeriodicBoundaries() {
  Boundaries bc;
  for (auto& f : bc.face) f.type = BoundaryType::kPeriodic;
  return bc;
}

// A closed box, counter-clockwise seen from outside.
inline TriangleMesh BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

}  // namespace hoverlab::cfd
