#include "sim/cfd/location_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hoverlab::cfd {

LocationGrid::LocationGrid(const Grid& grid, int c) : location(c) {
  for (int d = 0; d < 3; ++d) {
    const Axis& a = grid.axis[d];
    if (d == c)
      for (int i = 0; i <= a.n(); ++i) coord[d].push_back(a.face(i));
    else
      for (int i = 0; i < a.n(); ++i) coord[d].push_back(a.center(i));
  }
}

namespace {

// The stencil whose lower corner is LO (clamped into the grid), with weights from X.
Stencil StencilFromLower(const LocationGrid& g, const Eigen::Vector3d& x, const int last_at_or_below[3]) {
  int lo[3];
  double t[3];
  for (int d = 0; d < 3; ++d) {
    const auto& c = g.coord[d];
    if (c.size() == 1) {
      lo[d] = 0;
      t[d] = 0;
      continue;
    }
    lo[d] = std::clamp(last_at_or_below[d], 0, static_cast<int>(c.size()) - 2);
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

int LastAtOrBelow(const std::vector<double>& c, double x) {
  return static_cast<int>(std::upper_bound(c.begin(), c.end(), x) - c.begin()) - 1;
}

}  // namespace

Stencil TrilinearStencil(const LocationGrid& g, const Eigen::Vector3d& x) {
  int below[3];
  for (int d = 0; d < 3; ++d) below[d] = LastAtOrBelow(g.coord[d], x[d]);
  return StencilFromLower(g, x, below);
}

Stencil TrilinearStencil(const LocationGrid& g, const Eigen::Vector3d& x, const int cell[3]) {
  int below[3];
  for (int d = 0; d < 3; ++d) {
    if (d == g.location) {
      below[d] = cell[d];
      continue;
    }
    // Centres: centre i sits between faces i and i + 1.
    const auto& c = g.coord[d];
    const int i = cell[d];
    below[d] = i >= 0 && i < static_cast<int>(c.size()) && c[i] <= x[d] ? i : i - 1;
  }
  return StencilFromLower(g, x, below);
}

void FaceCells(const LocationGrid faces[3], const Eigen::Vector3d& x, int cell[3]) {
  for (int d = 0; d < 3; ++d) cell[d] = LastAtOrBelow(faces[d].coord[d], x[d]);
}

AxisLocator::AxisLocator(std::vector<double> c) : c_(std::move(c)) {
  const std::size_t n = c_.size();
  if (n < 2) return;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < n; ++i) smallest = std::min(smallest, c_[i + 1] - c_[i]);
  const double length = c_.back() - c_.front();
  if (!(smallest > 0) || !(length > 0)) return;  // repeated points: the binary search only
  const double bins = std::min(std::ceil(2 * length / smallest), 64.0 * static_cast<double>(n));
  inv_bin_ = bins / length;
  for (int b = 0; b < static_cast<int>(bins); ++b)
    guess_.push_back(hoverlab::cfd::LastAtOrBelow(c_, c_.front() + b / inv_bin_));
}

int AxisLocator::LastAtOrBelow(double x) const {
  if (guess_.empty()) return hoverlab::cfd::LastAtOrBelow(c_, x);
  const double s = (x - c_.front()) * inv_bin_;
  if (!(s >= 0 && s < static_cast<double>(guess_.size()))) return hoverlab::cfd::LastAtOrBelow(c_, x);
  int i = guess_[static_cast<std::size_t>(s)];
  // Rounding in the bin index can leave the guess a point off either way.
  const int last = static_cast<int>(c_.size()) - 1;
  while (i < last && c_[i + 1] <= x) ++i;
  while (i >= 0 && c_[i] > x) --i;
  return i;
}

double Interpolate(const Stencil& s, const Array3& a) {
  double v = 0;
  for (int m = 0; m < 8; ++m)
    if (s.weight[m] != 0) v += s.weight[m] * a(s.node[m][0], s.node[m][1], s.node[m][2]);
  return v;
}

}  // namespace hoverlab::cfd
