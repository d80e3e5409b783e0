#include "sim/cfd/ray_parity.h"

#include <algorithm>
#include <cmath>

namespace hoverlab::cfd {

std::vector<std::ptrdiff_t> InsidePoints(const LocationGrid& g, const TriangleMesh& mesh) {
  const int nx = g.n(0), ny = g.n(1);
  // Index arithmetic of an Array3 of G's size (one ghost layer on every side).
  const std::ptrdiff_t sy = nx + 2, sz = sy * (ny + 2);
  std::vector<std::ptrdiff_t> inside;
  if (mesh.triangles.empty()) return inside;
  // Nudged line positions: away from the grid's centre line, by a fraction of the spacing on that
  // side, so that the lines of a grid symmetric about its centre stay mirror images of each other
  // (a surface lying exactly on a line is then on the same side of both mirror lines). A line on
  // the centre itself is nudged upwards; it is its own mirror image, and only a surface lying in
  // the mirror plane would see the side.
  const auto nudged = [](const std::vector<double>& coord, double fraction) {
    const int n = static_cast<int>(coord.size());
    std::vector<double> out(n);
    const double centre = n > 0 ? 0.5 * (coord.front() + coord.back()) : 0;
    for (int j = 0; j < n; ++j) {
      const bool up = coord[j] >= centre;
      const int next = up ? j + 1 : j - 1;
      const double spacing = next >= 0 && next < n ? std::abs(coord[next] - coord[j]) : 1.0;
      out[j] = coord[j] + (up ? fraction : -fraction) * spacing;
    }
    return out;
  };
  const std::vector<double> ys = nudged(g.coord[1], 1.2345e-7), zs = nudged(g.coord[2], 2.3456e-7);
  // The lines [j0, j1) × [k0, k1) that the surface's bounding box covers.
  double y_lo = mesh.vertices[mesh.triangles[0][0]].y(), y_hi = y_lo;
  double z_lo = mesh.vertices[mesh.triangles[0][0]].z(), z_hi = z_lo;
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d& p = mesh.vertices[t[v]];
      y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
      z_lo = std::min(z_lo, p.z()), z_hi = std::max(z_hi, p.z());
    }
  const int j0 = static_cast<int>(std::lower_bound(ys.begin(), ys.end(), y_lo) - ys.begin());
  const int j1 = static_cast<int>(std::upper_bound(ys.begin(), ys.end(), y_hi) - ys.begin());
  const int k0 = static_cast<int>(std::lower_bound(zs.begin(), zs.end(), z_lo) - zs.begin());
  const int k1 = static_cast<int>(std::upper_bound(zs.begin(), zs.end(), z_hi) - zs.begin());
  if (j1 <= j0 || k1 <= k0) return inside;
  const int my = j1 - j0;
  std::vector<std::vector<double>> hits(static_cast<std::size_t>(my) * (k1 - k0));
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double det = (b.y() - a.y()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.y() - a.y());
    if (det == 0) continue;  // parallel to the rays
    const double ty0 = std::min({a.y(), b.y(), c.y()}), ty1 = std::max({a.y(), b.y(), c.y()});
    const double tz0 = std::min({a.z(), b.z(), c.z()}), tz1 = std::max({a.z(), b.z(), c.z()});
    const int tj0 = static_cast<int>(std::lower_bound(ys.begin(), ys.end(), ty0) - ys.begin());
    const int tj1 = static_cast<int>(std::upper_bound(ys.begin(), ys.end(), ty1) - ys.begin());
    const int tk0 = static_cast<int>(std::lower_bound(zs.begin(), zs.end(), tz0) - zs.begin());
    const int tk1 = static_cast<int>(std::upper_bound(zs.begin(), zs.end(), tz1) - zs.begin());
    for (int k = tk0; k < tk1; ++k)
      for (int j = tj0; j < tj1; ++j) {
        // Barycentric coordinates of the line's (y, z) in the triangle's projection.
        const double py = ys[j] - a.y(), pz = zs[k] - a.z();
        const double l1 = (py * (c.z() - a.z()) - pz * (c.y() - a.y())) / det;
        const double l2 = ((b.y() - a.y()) * pz - (b.z() - a.z()) * py) / det;
        if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
        hits[static_cast<std::size_t>(k - k0) * my + (j - j0)].push_back(a.x() + l1 * (b.x() - a.x()) +
                                                                          l2 * (c.x() - a.x()));
      }
  }
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j) {
      auto& h = hits[static_cast<std::size_t>(k - k0) * my + (j - j0)];
      if (h.empty()) continue;
      std::sort(h.begin(), h.end());
      // A point is inside when an odd number of crossings lie beyond it.
      std::size_t next = 0;
      for (int i = 0; i < nx; ++i) {
        while (next < h.size() && h[next] <= g.coord[0][i]) ++next;
        if ((h.size() - next) % 2 == 1) inside.push_back((i + 1) + sy * (j + 1) + sz * (k + 1));
      }
    }
  return inside;
}

std::vector<std::uint8_t> TagInside(const LocationGrid& g, const std::vector<TriangleMesh>& bodies) {
  std::vector<std::uint8_t> inside(static_cast<std::size_t>(g.n(0) + 2) * (g.n(1) + 2) * (g.n(2) + 2), 0);
  for (const TriangleMesh& mesh : bodies)
    for (const std::ptrdiff_t p : InsidePoints(g, mesh)) inside[p] = 1;
  return inside;
}

}  // namespace hoverlab::cfd
