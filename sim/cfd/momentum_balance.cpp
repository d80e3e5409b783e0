#include "sim/cfd/momentum_balance.h"

#include "sim/cfd/momentum.h"

namespace hoverlab::cfd {

Eigen::Vector3d WallPressureForceOnFluid(const Grid& grid, const Boundaries& bc, const FlowState& state, double rho) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int face = 0; face < 6; ++face) {
    if (bc.face[face].type != BoundaryType::kWall) continue;
    const int d = face / 2, t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2;
    const int cell = face % 2 == 0 ? 0 : grid.n(d) - 1;
    const double inward = face % 2 == 0 ? 1.0 : -1.0;
    double sum = 0;
    for (int b = 0; b < grid.n(t2); ++b)
      for (int a = 0; a < grid.n(t1); ++a) {
        int idx[3];
        idx[d] = cell;
        idx[t1] = a;
        idx[t2] = b;
        sum += state.phi(idx[0], idx[1], idx[2]) * grid.axis[t1].width(a) * grid.axis[t2].width(b);
      }
    f[d] += inward * rho * sum;
  }
  return f;
}

Eigen::Vector3d FluidMomentum(const Grid& grid, const FlowState& state, const std::vector<std::uint8_t>* solid[3],
                              double rho) {
  // The range of each component's points and their extent along each axis: the gap between
  // centres along the component, the width across.
  int lo[3][3], hi[3][3];
  std::vector<double> extent[3][3];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) {
      lo[c][d] = d == c ? FirstUpdatedFace(grid.axis[c]) : 0;  // boundary faces of a bounded axis carry no volume
      hi[c][d] = grid.n(d);
      for (int i = 0; i < hi[c][d]; ++i) extent[c][d].push_back(d == c ? grid.axis[d].gap(i) : grid.axis[d].width(i));
    }
  // The planes of the three components in one parallel loop (a fork and a barrier can each cost a
  // time slice on shared cores), each plane summed in row order and the planes added in plane
  // order: the sum does not depend on the thread count.
  const int nz = grid.n(2);
  std::vector<double> plane(3 * static_cast<std::size_t>(nz), 0.0);
#pragma omp parallel for schedule(static) if (grid.cells() >= kParallelCells)
  for (int ck = 0; ck < 3 * nz; ++ck) {
    const int c = ck / nz, k = ck % nz;
    if (k < lo[c][2]) continue;
    const Array3& u = state.vel[c];
    const std::uint8_t* is_solid = solid[c]->data();
    const double* ex = extent[c][0].data();
    double sum = 0;
    for (int j = lo[c][1]; j < hi[c][1]; ++j) {
      const std::ptrdiff_t row = u.index(0, j, k);
      const double* ur = u.data() + row;
      const std::uint8_t* sr = is_solid + row;
      const double ey = extent[c][1][j], ez = extent[c][2][k];
#pragma omp simd reduction(+ : sum)
      for (int i = lo[c][0]; i < hi[c][0]; ++i) sum += sr[i] ? 0.0 : ur[i] * (ex[i] * ey * ez);
    }
    plane[ck] = sum;
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int k = lo[c][2]; k < hi[c][2]; ++k) sum += plane[static_cast<std::size_t>(c) * nz + k];
    p[c] = rho * sum;
  }
  return p;
}

}  // namespace hoverlab::cfd
