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
      faces_{AxisLocator(locations_[0].coord[0]), AxisLocator(locations_[1].coord[1]),
             AxisLocator(locations_[2].coord[2])},
      density_kg_m3_(density_kg_m3),
      mu_(density_kg_m3 * nu_m2_s) {}

namespace {

// One axis of a trilinear stencil: the lower point, the step to the upper one (0 on an axis of one
// point) and the weights of the two.
struct AxisWeights {
  int lo, step;
  double w_lo, w_hi;
};

// Along points C of one axis, BELOW the last at or below x: the arithmetic of TrilinearStencil.
AxisWeights AlongAxis(const std::vector<double>& c, double x, int below) {
  if (c.size() == 1) return {0, 0, 1.0, 0.0};
  const int lo = std::clamp(below, 0, static_cast<int>(c.size()) - 2);
  const double t = std::clamp((x - c[lo]) / (c[lo + 1] - c[lo]), 0.0, 1.0);
  return {lo, 1, 1 - t, t};
}

// Interpolate(TrilinearStencil(...), a) from the three axes: the same weights, products and order.
double InterpolateAxes(const AxisWeights& ax, const AxisWeights& ay, const AxisWeights& az, const Array3& a) {
  double v = 0;
  for (int m = 0; m < 8; ++m) {
    const int ux = m & 1, uy = (m >> 1) & 1, uz = m >> 2;
    const double w = (ux ? ax.w_hi : ax.w_lo) * (uy ? ay.w_hi : ay.w_lo) * (uz ? az.w_hi : az.w_lo);
    if (w != 0) v += w * a(ax.lo + ux * ax.step, ay.lo + uy * ay.step, az.lo + uz * az.step);
  }
  return v;
}

}  // namespace

// The four locations share their axes: along d, velocity component d has the faces and the three
// others the centres. Each axis's two stencils are found once (a face search serves the centres
// too, as TrilinearStencil's CELL form says), then combined per location.
WallProbes::Sample WallProbes::SampleAt(const Eigen::Vector3d& x) const {
  int cell[3];  // as FaceCells gives it: one search for the four locations
  for (int d = 0; d < 3; ++d) cell[d] = faces_[d].LastAtOrBelow(x[d]);
  AxisWeights face[3], centre[3];
  for (int d = 0; d < 3; ++d) {
    face[d] = AlongAxis(locations_[d].coord[d], x[d], cell[d]);
    const std::vector<double>& c = locations_[3].coord[d];
    const int i = cell[d];
    centre[d] = AlongAxis(c, x[d], i >= 0 && i < static_cast<int>(c.size()) && c[i] <= x[d] ? i : i - 1);
  }
  Sample s;
  s.velocity[0] = InterpolateAxes(face[0], centre[1], centre[2], state_.vel[0]);
  s.velocity[1] = InterpolateAxes(centre[0], face[1], centre[2], state_.vel[1]);
  s.velocity[2] = InterpolateAxes(centre[0], centre[1], face[2], state_.vel[2]);
  s.phi = InterpolateAxes(centre[0], centre[1], centre[2], state_.phi);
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
