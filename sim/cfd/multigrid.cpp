#include "sim/cfd/multigrid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/input_error.h"

namespace hoverlab::cfd {
namespace {

void SetCoefficients(const Axis& axis, std::vector<double>& width, std::vector<double>& cm, std::vector<double>& cp) {
  const int n = axis.n();
  width.resize(n);
  cm.resize(n);
  cp.resize(n);
  for (int i = 0; i < n; ++i) {
    width[i] = axis.width(i);
    const bool lower_open = axis.periodic() ? n > 1 : i > 0;
    const bool upper_open = axis.periodic() ? n > 1 : i < n - 1;
    cm[i] = lower_open ? 1.0 / (axis.width(i) * axis.gap(i)) : 0.0;
    cp[i] = upper_open ? 1.0 / (axis.width(i) * axis.gap(i + 1)) : 0.0;
  }
}

// Threads pay off only on levels large enough to amortise a fork and a barrier.
bool Parallel(const auto& level) { return static_cast<long>(level.n[0]) * level.n[1] * level.n[2] >= kParallelCells; }

}  // namespace

void MultigridOptions::Check() const {
  if (max_cycles < 1) throw InputError("poisson.max_cycles: expected at least 1");
  if (pre_sweeps < 1 || post_sweeps < 1) throw InputError("poisson sweeps: expected at least 1");
}

PoissonMultigrid::PoissonMultigrid(const Grid& grid, MultigridOptions options) : options_(options) {
  Axis axes[3] = {grid.axis[0], grid.axis[1], grid.axis[2]};
  for (;;) {
    Level level;
    for (int d = 0; d < 3; ++d) {
      level.n[d] = axes[d].n();
      level.periodic[d] = axes[d].periodic();
      SetCoefficients(axes[d], level.width[d], level.cm[d], level.cp[d]);
    }
    level.phi = Array3(level.n[0], level.n[1], level.n[2]);
    level.rhs = Array3(level.n[0], level.n[1], level.n[2]);
    level.res = Array3(level.n[0], level.n[1], level.n[2]);
    levels_.push_back(std::move(level));
    bool can[3], any = false, stuck = false;
    for (int d = 0; d < 3; ++d) {
      const int n = axes[d].n();
      can[d] = n % 2 == 0 && n >= 4;
      any = any || can[d];
      stuck = stuck || (n > 1 && !can[d]);
    }
    if (!any || stuck) break;
    Axis coarse[3];
    for (int d = 0; d < 3; ++d) {
      if (!can[d]) {
        coarse[d] = axes[d];
        continue;
      }
      std::vector<double> faces;
      for (int i = 0; i <= axes[d].n(); i += 2) faces.push_back(axes[d].face(i));
      coarse[d] = Axis(faces, axes[d].periodic());
    }
    // Prolongation maps of the fine level just pushed.
    Level& fine = levels_.back();
    for (int d = 0; d < 3; ++d) {
      const int n = axes[d].n();
      fine.coarsened[d] = can[d];
      fine.c0[d].resize(n);
      fine.c1[d].resize(n);
      fine.w0[d].resize(n);
      for (int i = 0; i < n; ++i) {
        if (!can[d]) {
          fine.c0[d][i] = fine.c1[d][i] = i;
          fine.w0[d][i] = 1;
          continue;
        }
        const int parent = i / 2, nc = coarse[d].n();
        const double x = axes[d].center(i), xp = coarse[d].center(parent);
        int q = x < xp ? parent - 1 : parent + 1;
        double xq = coarse[d].center(q < 0 ? -1 : (q >= nc ? nc : q));  // ghost centres sit mirrored or wrapped
        if (q < 0 || q >= nc) {
          if (!coarse[d].periodic()) {
            fine.c0[d][i] = fine.c1[d][i] = parent;
            fine.w0[d][i] = 1;
            continue;
          }
          q = (q + nc) % nc;
        }
        fine.c0[d][i] = parent;
        fine.c1[d][i] = q;
        fine.w0[d][i] = (xq - x) / (xq - xp);
      }
    }
    for (int d = 0; d < 3; ++d) axes[d] = coarse[d];
  }
}

void PoissonMultigrid::FillPeriodicGhosts(const Level& level, Array3& a, bool single_cell_axes) const {
  const int nx = level.n[0], ny = level.n[1], nz = level.n[2];
  // A periodic axis of one cell has zero coefficients: its ghosts matter only to the caller.
  const bool fill[3] = {level.periodic[0] && (nx > 1 || single_cell_axes), level.periodic[1] && (ny > 1 || single_cell_axes),
                        level.periodic[2] && (nz > 1 || single_cell_axes)};
  if (fill[0]) {
#pragma omp parallel for schedule(static) if (Parallel(level))
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        a(-1, j, k) = a(nx - 1, j, k);
        a(nx, j, k) = a(0, j, k);
      }
  }
  if (fill[1]) {
#pragma omp parallel for schedule(static) if (Parallel(level))
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        a(i, -1, k) = a(i, ny - 1, k);
        a(i, ny, k) = a(i, 0, k);
      }
  }
  if (fill[2]) {
#pragma omp parallel for schedule(static) if (Parallel(level))
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        a(i, j, -1) = a(i, j, nz - 1);
        a(i, j, nz) = a(i, j, 0);
      }
  }
}

void PoissonMultigrid::Smooth(const Level& level, Array3& phi, const Array3& rhs, int sweeps) const {
  const int nx = level.n[0], ny = level.n[1], nz = level.n[2];
  const std::ptrdiff_t sy = phi.stride(1), sz = phi.stride(2);
  const double *cxm = level.cm[0].data(), *cxp = level.cp[0].data();
  const double *cym = level.cm[1].data(), *cyp = level.cp[1].data();
  const double *czm = level.cm[2].data(), *czp = level.cp[2].data();
  double* p = phi.data();
  const double* b = rhs.data();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (int color = 0; color < 2; ++color) {
      FillPeriodicGhosts(level, phi);
#pragma omp parallel for collapse(2) schedule(static) if (Parallel(level))
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
          const double cy0 = cym[j], cy1 = cyp[j], cz0 = czm[k], cz1 = czp[k];
          const double dyz = cy0 + cy1 + cz0 + cz1;
          for (int i = (j + k + color) & 1; i < nx; i += 2) {
            const std::ptrdiff_t c = phi.index(i, j, k);
            const double s = cxm[i] * p[c - 1] + cxp[i] * p[c + 1] + cy0 * p[c - sy] + cy1 * p[c + sy] +
                             cz0 * p[c - sz] + cz1 * p[c + sz];
            p[c] = (s - b[c]) / (cxm[i] + cxp[i] + dyz);
          }
        }
    }
  }
}

void PoissonMultigrid::ComputeResidual(const Level& level, Array3& phi, const Array3& rhs, Array3& res) const {
  const int nx = level.n[0], ny = level.n[1], nz = level.n[2];
  const std::ptrdiff_t sy = phi.stride(1), sz = phi.stride(2);
  FillPeriodicGhosts(level, phi);
  const double* p = phi.data();
  const double* b = rhs.data();
  double* r = res.data();
#pragma omp parallel for collapse(2) schedule(static) if (Parallel(level))
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const double cy0 = level.cm[1][j], cy1 = level.cp[1][j], cz0 = level.cm[2][k], cz1 = level.cp[2][k];
      for (int i = 0; i < nx; ++i) {
        const std::ptrdiff_t c = phi.index(i, j, k);
        const double lp = level.cm[0][i] * (p[c - 1] - p[c]) + level.cp[0][i] * (p[c + 1] - p[c]) +
                          cy0 * (p[c - sy] - p[c]) + cy1 * (p[c + sy] - p[c]) + cz0 * (p[c - sz] - p[c]) +
                          cz1 * (p[c + sz] - p[c]);
        r[c] = b[c] - lp;
      }
    }
}

double PoissonMultigrid::MaxAbs(const Level& level, const Array3& a) const {
  double m = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (Parallel(level))
  for (int k = 0; k < level.n[2]; ++k)
    for (int j = 0; j < level.n[1]; ++j)
      for (int i = 0; i < level.n[0]; ++i) m = std::max(m, std::abs(a(i, j, k)));
  return m;
}

void PoissonMultigrid::RemoveMean(const Level& level, Array3& a) const {
  const int nz = level.n[2];
  std::vector<double> plane_sum(nz), plane_volume(nz);
#pragma omp parallel for schedule(static) if (Parallel(level))
  for (int k = 0; k < nz; ++k) {
    double s = 0, v = 0;
    for (int j = 0; j < level.n[1]; ++j)
      for (int i = 0; i < level.n[0]; ++i) {
        const double vol = level.width[0][i] * level.width[1][j];
        s += vol * a(i, j, k);
        v += vol;
      }
    plane_sum[k] = s * level.width[2][k];
    plane_volume[k] = v * level.width[2][k];
  }
  double s = 0, v = 0;
  for (int k = 0; k < nz; ++k) s += plane_sum[k], v += plane_volume[k];
  const double mean = s / v;
#pragma omp parallel for collapse(2) schedule(static) if (Parallel(level))
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < level.n[1]; ++j)
      for (int i = 0; i < level.n[0]; ++i) a(i, j, k) -= mean;
}

void PoissonMultigrid::SolveCoarsest() {
  Level& c = levels_.back();
  RemoveMean(c, c.rhs);
  ComputeResidual(c, c.phi, c.rhs, c.res);
  const double start = MaxAbs(c, c.res);
  for (int done = 0; done < options_.max_coarsest_sweeps; done += 10) {
    Smooth(c, c.phi, c.rhs, 10);
    ComputeResidual(c, c.phi, c.rhs, c.res);
    if (MaxAbs(c, c.res) <= 1e-6 * start) break;
  }
}

void PoissonMultigrid::VCycle(int l) {
  if (l == levels() - 1) {
    SolveCoarsest();
    return;
  }
  Level& f = levels_[l];
  Level& c = levels_[l + 1];
  Smooth(f, f.phi, f.rhs, options_.pre_sweeps);
  ComputeResidual(f, f.phi, f.rhs, f.res);
  // Restriction: the volume-weighted mean of the children's residuals.
  const int sx = f.coarsened[0] ? 2 : 1, sy = f.coarsened[1] ? 2 : 1, sz = f.coarsened[2] ? 2 : 1;
#pragma omp parallel for collapse(2) schedule(static) if (Parallel(c))
  for (int K = 0; K < c.n[2]; ++K)
    for (int J = 0; J < c.n[1]; ++J)
      for (int I = 0; I < c.n[0]; ++I) {
        double s = 0;
        for (int k = sz * K; k < sz * K + sz; ++k)
          for (int j = sy * J; j < sy * J + sy; ++j)
            for (int i = sx * I; i < sx * I + sx; ++i)
              s += f.width[0][i] * f.width[1][j] * f.width[2][k] * f.res(i, j, k);
        c.rhs(I, J, K) = s / (c.width[0][I] * c.width[1][J] * c.width[2][K]);
        c.phi(I, J, K) = 0;
      }
  VCycle(l + 1);
  // Prolongation: trilinear between coarse centres, added to the fine iterate.
#pragma omp parallel for collapse(2) schedule(static) if (Parallel(f))
  for (int k = 0; k < f.n[2]; ++k)
    for (int j = 0; j < f.n[1]; ++j)
      for (int i = 0; i < f.n[0]; ++i) {
        const int xs[2] = {f.c0[0][i], f.c1[0][i]}, ys[2] = {f.c0[1][j], f.c1[1][j]}, zs[2] = {f.c0[2][k], f.c1[2][k]};
        const double wx[2] = {f.w0[0][i], 1 - f.w0[0][i]}, wy[2] = {f.w0[1][j], 1 - f.w0[1][j]},
                     wz[2] = {f.w0[2][k], 1 - f.w0[2][k]};
        double e = 0;
        for (int c2 = 0; c2 < 2; ++c2)
          for (int c1 = 0; c1 < 2; ++c1)
            for (int c0 = 0; c0 < 2; ++c0) e += wx[c0] * wy[c1] * wz[c2] * c.phi(xs[c0], ys[c1], zs[c2]);
        f.phi(i, j, k) += e;
      }
  Smooth(f, f.phi, f.rhs, options_.post_sweeps);
}

void PoissonMultigrid::Residual(const Array3& rhs, Array3& phi, Array3* residual) const {
  *residual = Array3(levels_[0].n[0], levels_[0].n[1], levels_[0].n[2]);
  ComputeResidual(levels_[0], phi, rhs, *residual);
}

PoissonSummary PoissonMultigrid::Solve(Array3& rhs, Array3* phi, double tolerance) {
  Level& f = levels_[0];
  assert(rhs.n(0) == f.n[0] && rhs.n(1) == f.n[1] && rhs.n(2) == f.n[2]);
  RemoveMean(f, rhs);
  // The finest level works on the caller's arrays (no copies of the two largest fields).
  std::swap(f.rhs, rhs);
  std::swap(f.phi, *phi);
  PoissonSummary summary;
  ComputeResidual(f, f.phi, f.rhs, f.res);
  summary.initial_residual = summary.residual = MaxAbs(f, f.res);
  summary.cycles = 0;
  while (summary.residual > tolerance && summary.cycles < options_.max_cycles && std::isfinite(summary.residual)) {
    VCycle(0);
    ComputeResidual(f, f.phi, f.rhs, f.res);
    summary.residual = MaxAbs(f, f.res);
    ++summary.cycles;
  }
  summary.converged = summary.residual <= tolerance;
  RemoveMean(f, f.phi);
  FillPeriodicGhosts(f, f.phi, true);
  std::swap(f.rhs, rhs);
  std::swap(f.phi, *phi);
  return summary;
}

}  // namespace hoverlab::cfd
