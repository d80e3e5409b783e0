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
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    const Array3& u = state.vel[c];
    const std::uint8_t* is_solid = solid[c]->data();
    int lo[3] = {0, 0, 0}, hi[3] = {grid.n(0), grid.n(1), grid.n(2)};
    lo[c] = FirstUpdatedFace(grid.axis[c]);  // boundary faces of a bounded axis carry no volume
    // The extent of a point along each axis: the gap between centres along c, the width across.
    std::vector<double> extent[3];
    for (int d = 0; d < 3; ++d)
      for (int i = 0; i < hi[d]; ++i) extent[d].push_back(d == c ? grid.axis[d].gap(i) : grid.axis[d].width(i));
    // The planes in parallel, each summed in row order, the planes added in plane order: the sum
    // does not depend on the thread count.
    std::vector<double> plane(hi[2]);
#pragma omp parallel for schedule(static) if (grid.cells() >= kParallelCells)
    for (int k = lo[2]; k < hi[2]; ++k) {
      double sum = 0;
      for (int j = lo[1]; j < hi[1]; ++j) {
        const std::ptrdiff_t row = u.index(0, j, k);
        const double* ur = u.data() + row;
        const std::uint8_t* sr = is_solid + row;
        const double* ex = extent[0].data();
        const double ey = extent[1][j], ez = extent[2][k];
#pragma omp simd reduction(+ : sum)
        for (int i = lo[0]; i < hi[0]; ++i) sum += sr[i] ? 0.0 : ur[i] * (ex[i] * ey * ez);
      }
      plane[k] = sum;
    }
    double sum = 0;
    for (int k = lo[2]; k < hi[2]; ++k) sum += plane[k];
    p[c] = rho * sum;
  }
  return p;
}

}  // namespace hoverlab::cfd
