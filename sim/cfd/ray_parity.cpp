#include "sim/cfd/ray_parity.h"

#include <algorithm>
#include <cmath>

#include "sim/cfd/array3.h"

namespace hoverlab::cfd {

std::vector<std::uint8_t> TagInside(const LocationGrid& g, const std::vector<TriangleMesh>& bodies) {
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
  const Array3 shape(nx, ny, nz);
  std::vector<std::uint8_t> inside(shape.values().size(), 0);
  // Nudged line positions.
  std::vector<double> ys(ny), zs(nz);
  for (int j = 0; j < ny; ++j) ys[j] = g.coord[1][j] + 1.2345e-7 * (j + 1 < ny ? g.coord[1][j + 1] - g.coord[1][j] : 1.0);
  for (int k = 0; k < nz; ++k) zs[k] = g.coord[2][k] + 2.3456e-7 * (k + 1 < nz ? g.coord[2][k + 1] - g.coord[2][k] : 1.0);
  for (const TriangleMesh& mesh : bodies) {
    std::vector<std::vector<double>> hits(static_cast<std::size_t>(ny) * nz);
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[t[0]];
      const Eigen::Vector3d& b = mesh.vertices[t[1]];
      const Eigen::Vector3d& c = mesh.vertices[t[2]];
      const double det = (b.y() - a.y()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.y() - a.y());
      if (det == 0) continue;  // parallel to the rays
      const double y0 = std::min({a.y(), b.y(), c.y()}), y1 = std::max({a.y(), b.y(), c.y()});
      const double z0 = std::min({a.z(), b.z(), c.z()}), z1 = std::max({a.z(), b.z(), c.z()});
      const int j0 = static_cast<int>(std::lower_bound(ys.begin(), ys.end(), y0) - ys.begin());
      const int j1 = static_cast<int>(std::upper_bound(ys.begin(), ys.end(), y1) - ys.begin());
      const int k0 = static_cast<int>(std::lower_bound(zs.begin(), zs.end(), z0) - zs.begin());
      const int k1 = static_cast<int>(std::upper_bound(zs.begin(), zs.end(), z1) - zs.begin());
      for (int k = k0; k < k1; ++k)
        for (int j = j0; j < j1; ++j) {
          // Barycentric coordinates of the line's (y, z) in the triangle's projection.
          const double py = ys[j] - a.y(), pz = zs[k] - a.z();
          const double l1 = (py * (c.z() - a.z()) - pz * (c.y() - a.y())) / det;
          const double l2 = ((b.y() - a.y()) * pz - (b.z() - a.z()) * py) / det;
          if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
          hits[static_cast<std::size_t>(k) * ny + j].push_back(a.x() + l1 * (b.x() - a.x()) + l2 * (c.x() - a.x()));
        }
    }
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        auto& h = hits[static_cast<std::size_t>(k) * ny + j];
        if (h.empty()) continue;
        std::sort(h.begin(), h.end());
        // A point is inside when an odd number of crossings lie beyond it.
        std::size_t beyond = h.size();
        std::size_t next = 0;
        for (int i = 0; i < nx; ++i) {
          while (next < h.size() && h[next] <= g.coord[0][i]) ++next;
          beyond = h.size() - next;
          if (beyond % 2 == 1) inside[shape.index(i, j, k)] = 1;
        }
      }
  }
  return inside;
}

}  // namespace hoverlab::cfd
