#include "sim/cfd/surface_forces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>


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

WallProbes::WallProbes(const Grid& grid, const FlowState& state, double density_kg_m3, double nu_m2_s)
    : state_(state),
      locations_{LocationGrid(grid, 0), LocationGrid(grid, 1), LocationGrid(grid, 2), LocationGrid(grid, 3)},
      density_kg_m3_(density_kg_m3),
      mu_(density_kg_m3 * nu_m2_s) {}

WallProbes::Sample WallProbes::SampleAt(const Eigen::Vector3d& x) const {
  int cell[3];
  FaceCells(locations_, x, cell);  // one search for the four locations
  Sample s;
  for (int c = 0; c < 3; ++c) s.velocity[c] = Interpolate(TrilinearStencil(locations_[c], x, cell), state_.vel[c]);
  s.phi = Interpolate(TrilinearStencil(locations_[3], x, cell), state_.phi);
  return s;
}

Traction WallProbes::At(const Eigen::Vector3d& xs, const Eigen::Vector3d& n, double h,
                        const Eigen::Vector3d& wall_velocity_m_s, double wall_normal_acceleration_m_s2) const {
  const double d1 = 1.5 * h, d2 = 3 * h, d3 = 4.5 * h;
  const Eigen::Vector3d x1 = xs + d1 * n, x2 = xs + d2 * n, x3 = xs + d3 * n;
  const Sample s1 = SampleAt(x1), s2 = SampleAt(x2), s3 = SampleAt(x3);
  const double p1 = density_kg_m3_ * s1.phi, p2 = density_kg_m3_ * s2.phi;
  const double slope = -density_kg_m3_ * wall_normal_acceleration_m_s2;  // ∂p/∂n at the wall
  const double pw = (d2 * d2 * p1 - d1 * d1 * p2 - slope * d1 * d2 * (d2 - d1)) / (d2 * d2 - d1 * d1);
  const Eigen::Vector3d& uw = wall_velocity_m_s;
  const Eigen::Vector3d dudn = (18 * (s1.velocity - uw) - 9 * (s2.velocity - uw) + 2 * (s3.velocity - uw)) / (9 * h);
  return {-pw * n, mu_ * (dudn - dudn.dot(n) * n)};
}

SurfaceForces ComputeSurfaceForces(const Grid& grid, const FlowState& state, const std::vector<TriangleMesh>& bodies,
                                   double density_kg_m3, double nu_m2_s, const Eigen::Vector3d& moment_center_m) {
  const WallProbes probes(grid, state, density_kg_m3, nu_m2_s);
  SurfaceForces out;
  for (const TriangleMesh& m : bodies)
    for (const Eigen::Vector3i& t : m.triangles) {
      const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double area = 0.5 * cross.norm();
      if (area == 0) continue;
      const Eigen::Vector3d n = cross.normalized(), xs = (a + b + c) / 3;
      const Traction traction = probes.At(xs, n, LocalCellSize(grid, xs));
      const Eigen::Vector3d fp = traction.pressure_Pa * area, f = fp + traction.shear_Pa * area;
      out.pressure_force_N += fp;
      out.force_N += f;
      out.moment_Nm += (xs - moment_center_m).cross(f);
    }
  return out;
}

}  // namespace hoverlab::cfd
