#include "sim/cfd/location_grid.h"

#include <algorithm>

namespace hoverlab::cfd {

LocationGrid::LocationGrid(const Grid& grid, int c) {
  for (int d = 0; d < 3; ++d) {
    const Axis& a = grid.axis[d];
    if (d == c)
      for (int i = 0; i <= a.n(); ++i) coord[d].push_back(a.face(i));
    else
      for (int i = 0; i < a.n(); ++i) coord[d].push_back(a.center(i));
  }
}

Stencil TrilinearStencil(const LocationGrid& g, const Eigen::Vector3d& x) {
  int lo[3];
  double t[3];
  for (int d = 0; d < 3; ++d) {
    const auto& c = g.coord[d];
    if (c.size() == 1) {
      lo[d] = 0;
      t[d] = 0;
      continue;
    }
    const auto it = std::upper_bound(c.begin(), c.end(), x[d]);
    lo[d] = std::clamp(static_cast<int>(it - c.begin()) - 1, 0, static_cast<int>(c.size()) - 2);
    t[d] = std::clamp((x[d] - c[lo[d]]) / (c[lo[d] + 1] - c[lo[d]]), 0.0, 1.0);
  }
  Stencil s;
  for (int m = 0; m < 8; ++m) {
    double w = 1;
    for (int d = 0; d < 3; ++d) {
      const int up = (m >> d) & 1;
      const bool single = g.coord[d].size() == 1;
      s.node[m][d] = lo[d] + (single ? 0 : up);
      w *= single ? (up ? 0.0 : 1.0) : (up ? t[d] : 1 - t[d]);
    }
    s.weight[m] = w;
  }
  return s;
}

double Interpolate(const Stencil& s, const Array3& a) {
  double v = 0;
  for (int m = 0; m < 8; ++m)
    if (s.weight[m] != 0) v += s.weight[m] * a(s.node[m][0], s.node[m][1], s.node[m][2]);
  return v;
}

}  // namespace hoverlab::cfd
