#include "sim/cfd/momentum.h"

namespace hoverlab::cfd {

void ComputeExplicitTerms(const Grid& grid, double nu_m2_s, const Array3 vel[3], Array3 out[3]) {
  for (int d = 0; d < 3; ++d) {
    const Array3& A = vel[d];
    const double* a = A.data();
    double* h = out[d].data();
    int lo[3], hi[3];
    for (int e = 0; e < 3; ++e) {
      lo[e] = e == d ? FirstUpdatedFace(grid.axis[e]) : 0;
      hi[e] = grid.n(e);  // exclusive: faces up to n − 1, cells up to n − 1
    }
    const Axis& ad = grid.axis[d];
    const std::ptrdiff_t sd = A.stride(d);
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
#pragma omp parallel for collapse(2) schedule(static) if (grid.cells() >= kParallelCells)
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j)
        for (int i = lo[0]; i < hi[0]; ++i) {
          const int idx[3] = {i, j, k};
          const std::ptrdiff_t p = A.index(i, j, k);
          const int m = idx[d];
          // Along d: u_d u_d at the two neighbouring cell centres.
          const double a0 = a[p - sd], a1 = a[p], a2 = a[p + sd];
          double conv = (0.25 * (a1 + a2) * (a1 + a2) - 0.25 * (a0 + a1) * (a0 + a1)) / ad.gap(m);
          double diff = ((a2 - a1) / ad.width(m) - (a1 - a0) / ad.width(m - 1)) / ad.gap(m);
          // Across: u_e u_d on the edges at the lower and upper e-faces of this point's e-cell.
          for (const int e : {e1, e2}) {
            const Array3& B = vel[e];
            const double* b = B.data();
            const Axis& ae = grid.axis[e];
            const int c = idx[e];
            const std::ptrdiff_t q = B.index(i, j, k), bd = B.stride(d), be = B.stride(e), se = A.stride(e);
            const double wd = ad.face_weight(m);
            const double ue_hi = (1 - wd) * b[q - bd + be] + wd * b[q + be];
            const double ue_lo = (1 - wd) * b[q - bd] + wd * b[q];
            const double w_hi = ae.face_weight(c + 1), w_lo = ae.face_weight(c);
            const double ud_hi = (1 - w_hi) * a1 + w_hi * a[p + se];
            const double ud_lo = (1 - w_lo) * a[p - se] + w_lo * a1;
            conv += (ue_hi * ud_hi - ue_lo * ud_lo) / ae.width(c);
            diff += ((a[p + se] - a1) / ae.gap(c + 1) - (a1 - a[p - se]) / ae.gap(c)) / ae.width(c);
          }
          h[p] = -conv + nu_m2_s * diff;
        }
  }
}

}  // namespace hoverlab::cfd
