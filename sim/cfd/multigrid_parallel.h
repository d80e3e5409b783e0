// What the multigrid cycle (multigrid.cpp) and its flexible-CG loop (multigrid_krylov.cpp) share:
// when a level runs on several threads, and reductions summed in plane order.
#pragma once

#include <array>
#include <vector>

#include "sim/cfd/array3.h"

namespace hoverlab::cfd::multigrid {

// Threads pay off only on levels large enough to amortise a fork and a barrier. A sweep has
// several barriers, each of which waits a whole time slice when another process holds a core:
// levels below 64³ cells run on one thread.
inline bool Parallel(const auto& level) { return static_cast<long>(level.n[0]) * level.n[1] * level.n[2] >= 8 * kParallelCells; }

// Σ_k fn(k) (N values at once) summed in plane order, independent of the thread count.
template <int N, typename Fn>
std::array<double, N> PlaneSums(int nz, bool parallel, Fn fn) {
  std::vector<std::array<double, N>> plane(nz);
#pragma omp parallel for schedule(static) if (parallel)
  for (int k = 0; k < nz; ++k) plane[k] = fn(k);
  std::array<double, N> total{};
  for (const auto& p : plane)
    for (int m = 0; m < N; ++m) total[m] += p[m];
  return total;
}

}  // namespace hoverlab::cfd::multigrid
