#include "sim/cfd/surface_forces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/cfd/location_grid.h"

namespace hoverlab::cfd {

double LocalCellSize(const Grid& grid, const Eigen::Vector3d& x) {
  double w[3], known = 0;
  int count = 0;
  for (int d = 0; d < 3; ++d) {
    w[d] = 0;
    if (grid.n(d) == 1) continue;
    const auto& f = grid.axis[d].faces();
    const int i =
        std::clamp(static_cast<int>(std::upper_bound(f.begin(), f.end(), x[d]) - f.begin()) - 1, 0, grid.n(d) - 1);
    w[d] = grid.axis[d].width(i);
    known += w[d];
    ++count;
  }
  double v = 1;
  for (int d = 0; d < 3; ++d) v *= w[d] > 0 ? w[d] : known / count;
  return std::cbrt(v);
}

SurfaceForces ComputeSurfaceForces(const Grid& grid, const FlowState& state, const std::vector<TriangleMesh>& bodies,
                                   double density_kg_m3, double nu_m2_s, const Eigen::Vector3d& moment_center_m) {
  const LocationGrid locations[4] = {LocationGrid(grid, 0), LocationGrid(grid, 1), LocationGrid(grid, 2),
                                     LocationGrid(grid, 3)};
  auto velocity = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d u;
    for (int c = 0; c < 3; ++c) u[c] = Interpolate(TrilinearStencil(locations[c], x), state.vel[c]);
    return u;
  };
  SurfaceForces out;
  const double mu = density_kg_m3 * nu_m2_s;
  for (const TriangleMesh& m : bodies)
    for (const Eigen::Vector3i& t : m.triangles) {
      const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double area = 0.5 * cross.norm();
      if (area == 0) continue;
      const Eigen::Vector3d n = cross.normalized(), xs = (a + b + c) / 3;
      const double h = LocalCellSize(grid, xs), d1 = 1.5 * h, d2 = 3 * h, d3 = 4.5 * h;
      const Eigen::Vector3d x1 = xs + d1 * n, x2 = xs + d2 * n, x3 = xs + d3 * n;
      const double p1 = density_kg_m3 * Interpolate(TrilinearStencil(locations[3], x1), state.phi);
      const double p2 = density_kg_m3 * Interpolate(TrilinearStencil(locations[3], x2), state.phi);
      const double pw = (d2 * d2 * p1 - d1 * d1 * p2) / (d2 * d2 - d1 * d1);
      const Eigen::Vector3d dudn = (18 * velocity(x1) - 9 * velocity(x2) + 2 * velocity(x3)) / (9 * h);
      const Eigen::Vector3d shear = mu * (dudn - dudn.dot(n) * n);
      const Eigen::Vector3d fp = -pw * n * area, f = fp + shear * area;
      out.pressure_force_N += fp;
      out.force_N += f;
      out.moment_Nm += (xs - moment_center_m).cross(f);
    }
  return out;
}

}  // namespace hoverlab::cfd
