#include "sim/cfd/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hoverlab::cfd {

void Divergence(const Grid& grid, const Array3 vel[3], Array3* out) {
  const int nx = grid.n(0), ny = grid.n(1), nz = grid.n(2);
#pragma omp parallel for collapse(2) schedule(static) if (grid.cells() >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        (*out)(i, j, k) = (vel[0](i + 1, j, k) - vel[0](i, j, k)) / grid.axis[0].width(i) +
                          (vel[1](i, j + 1, k) - vel[1](i, j, k)) / grid.axis[1].width(j) +
                          (vel[2](i, j, k + 1) - vel[2](i, j, k)) / grid.axis[2].width(k);
}

double MaxAbsDivergence(const Grid& grid, const Array3 vel[3]) {
  double m = 0;
  const int nx = grid.n(0), ny = grid.n(1), nz = grid.n(2);
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (grid.cells() >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m = std::max(m, std::abs((vel[0](i + 1, j, k) - vel[0](i, j, k)) / grid.axis[0].width(i) +
                                 (vel[1](i, j + 1, k) - vel[1](i, j, k)) / grid.axis[1].width(j) +
                                 (vel[2](i, j, k + 1) - vel[2](i, j, k)) / grid.axis[2].width(k)));
  return m;
}

namespace {

// Σ_d |ū_d| / h_d at the centre of cell (i, j, k).
double CellConvective(const Grid& grid, const Array3 vel[3], int i, int j, int k) {
  return std::abs(vel[0](i + 1, j, k) + vel[0](i, j, k)) / (2 * grid.axis[0].width(i)) +
         std::abs(vel[1](i, j + 1, k) + vel[1](i, j, k)) / (2 * grid.axis[1].width(j)) +
         std::abs(vel[2](i, j, k + 1) + vel[2](i, j, k)) / (2 * grid.axis[2].width(k));
}

}  // namespace

double CflNumber(const Grid& grid, const Array3 vel[3], double dt_s) {
  double m = 0;
  bool finite = true;
  const int nx = grid.n(0), ny = grid.n(1), nz = grid.n(2);
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) reduction(&& : finite) if (grid.cells() >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double c = CellConvective(grid, vel, i, j, k);
        finite = finite && std::isfinite(c);
        m = std::max(m, c);
      }
  return finite ? m * dt_s : std::numeric_limits<double>::infinity();
}

CflCell LargestCflCell(const Grid& grid, const Array3 vel[3], double dt_s) {
  CflCell best;
  best.cfl = -1;
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const double c = CellConvective(grid, vel, i, j, k);
        if (!std::isfinite(c)) return {std::numeric_limits<double>::infinity(), i, j, k};
        if (c * dt_s > best.cfl) best = {c * dt_s, i, j, k};
      }
  return best;
}

double KineticEnergyPerDensity(const Grid& grid, const Array3 vel[3]) {
  const int nx = grid.n(0), ny = grid.n(1), nz = grid.n(2);
  std::vector<double> plane(nz);
#pragma omp parallel for schedule(static) if (grid.cells() >= kParallelCells)
  for (int k = 0; k < nz; ++k) {
    double s = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double u = 0.5 * (vel[0](i + 1, j, k) + vel[0](i, j, k));
        const double v = 0.5 * (vel[1](i, j + 1, k) + vel[1](i, j, k));
        const double w = 0.5 * (vel[2](i, j, k + 1) + vel[2](i, j, k));
        s += 0.5 * (u * u + v * v + w * w) * grid.axis[0].width(i) * grid.axis[1].width(j) * grid.axis[2].width(k);
      }
    plane[k] = s;
  }
  double total = 0;
  for (double s : plane) total += s;  // in plane order: independent of the thread count
  return total;
}

}  // namespace hoverlab::cfd
