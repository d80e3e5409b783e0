#include "sim/cfd/hypre_poisson.h"

#include <HYPRE_struct_ls.h>
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "core/input_error.h"

namespace hoverlab::cfd {
namespace {

void EnsureMpiAndHypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      MPI_Init(nullptr, nullptr);
      HYPRE_Init();
      std::atexit([] {
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (finalized) return;
        HYPRE_Finalize();
        MPI_Finalize();
      });
    } else {
      HYPRE_Init();
    }
  });
}

}  // namespace

struct HyprePoisson::Impl {
  int n[3] = {0, 0, 0};
  bool periodic[3] = {false, false, false};
  std::vector<double> width[3], cm[3], cp[3];
  PoissonOptions options;
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix a = nullptr;
  HYPRE_StructVector b = nullptr, x = nullptr;
  HYPRE_StructSolver pcg = nullptr, pfmg = nullptr;
  HYPRE_Int lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  std::vector<double> buffer;
  double setup_s = 0;

  double Volume(int i, int j, int k) const { return width[0][i] * width[1][j] * width[2][k]; }
  // max |rhs − Lφ|, with the periodic ghosts of PHI filled first.
  double MaxResidual(Array3& phi, const Array3& rhs) const;
};

double HyprePoisson::Impl::MaxResidual(Array3& phi, const Array3& rhs) const {
  const int nx = n[0], ny = n[1], nz = n[2];
  if (periodic[0])
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) phi(-1, j, k) = phi(nx - 1, j, k), phi(nx, j, k) = phi(0, j, k);
  if (periodic[1])
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) phi(i, -1, k) = phi(i, ny - 1, k), phi(i, ny, k) = phi(i, 0, k);
  if (periodic[2])
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) phi(i, j, -1) = phi(i, j, nz - 1), phi(i, j, nz) = phi(i, j, 0);
  double m = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (static_cast<long>(nx) * ny * nz >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double c = phi(i, j, k);
        const double lp = cm[0][i] * (phi(i - 1, j, k) - c) + cp[0][i] * (phi(i + 1, j, k) - c) +
                          cm[1][j] * (phi(i, j - 1, k) - c) + cp[1][j] * (phi(i, j + 1, k) - c) +
                          cm[2][k] * (phi(i, j, k - 1) - c) + cp[2][k] * (phi(i, j, k + 1) - c);
        m = std::max(m, std::abs(rhs(i, j, k) - lp));
      }
  return m;
}

HyprePoisson::HyprePoisson(const Grid& grid, const PoissonOptions& options) : impl_(std::make_unique<Impl>()) {
  EnsureMpiAndHypre();
  const auto start = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  m.options = options;
  HYPRE_Int periodic[3] = {0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const Axis& axis = grid.axis[d];
    m.n[d] = axis.n();
    m.upper[d] = axis.n() - 1;
    m.periodic[d] = axis.periodic();
    if (axis.periodic() && axis.n() > 1) periodic[d] = axis.n();
    m.width[d].resize(axis.n());
    m.cm[d].resize(axis.n());
    m.cp[d].resize(axis.n());
    for (int i = 0; i < axis.n(); ++i) {
      const bool lower_open = axis.periodic() ? axis.n() > 1 : i > 0;
      const bool upper_open = axis.periodic() ? axis.n() > 1 : i < axis.n() - 1;
      m.width[d][i] = axis.width(i);
      m.cm[d][i] = lower_open ? 1.0 / (axis.width(i) * axis.gap(i)) : 0.0;
      m.cp[d][i] = upper_open ? 1.0 / (axis.width(i) * axis.gap(i + 1)) : 0.0;
    }
  }
  const MPI_Comm comm = MPI_COMM_SELF;
  HYPRE_StructGridCreate(comm, 3, &m.grid);
  HYPRE_StructGridSetExtents(m.grid, m.lower, m.upper);
  HYPRE_StructGridSetPeriodic(m.grid, periodic);
  HYPRE_StructGridAssemble(m.grid);
  HYPRE_Int offsets[7][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  HYPRE_StructStencilCreate(3, 7, &m.stencil);
  for (HYPRE_Int e = 0; e < 7; ++e) HYPRE_StructStencilSetElement(m.stencil, e, offsets[e]);
  HYPRE_StructMatrixCreate(comm, m.grid, m.stencil, &m.a);
  HYPRE_StructMatrixInitialize(m.a);
  // −V L, symmetric positive semidefinite: V_i c⁺_i = V_{i+1} c⁻_{i+1} = (cross-section)/gap.
  const long cells = grid.cells();
  std::vector<double> values(static_cast<std::size_t>(cells) * 7);
  std::size_t at = 0;
  for (int k = 0; k < m.n[2]; ++k)
    for (int j = 0; j < m.n[1]; ++j)
      for (int i = 0; i < m.n[0]; ++i) {
        const double v = m.Volume(i, j, k);
        const double c[6] = {m.cm[0][i], m.cp[0][i], m.cm[1][j], m.cp[1][j], m.cm[2][k], m.cp[2][k]};
        double diag = 0;
        for (double ce : c) diag += ce;
        values[at++] = v * diag;
        for (double ce : c) values[at++] = -v * ce;
      }
  HYPRE_Int entries[7] = {0, 1, 2, 3, 4, 5, 6};
  HYPRE_StructMatrixSetBoxValues(m.a, m.lower, m.upper, 7, entries, values.data());
  HYPRE_StructMatrixAssemble(m.a);
  for (HYPRE_StructVector* v : {&m.b, &m.x}) {
    HYPRE_StructVectorCreate(comm, m.grid, v);
    HYPRE_StructVectorInitialize(*v);
    HYPRE_StructVectorAssemble(*v);
  }
  HYPRE_StructPCGCreate(comm, &m.pcg);
  HYPRE_StructPCGSetTwoNorm(m.pcg, 1);
  HYPRE_StructPCGSetTol(m.pcg, 0.0);
  HYPRE_StructPCGSetMaxIter(m.pcg, options.max_cycles);
  HYPRE_StructPFMGCreate(comm, &m.pfmg);
  HYPRE_StructPFMGSetMaxIter(m.pfmg, 1);
  HYPRE_StructPFMGSetTol(m.pfmg, 0.0);
  HYPRE_StructPFMGSetZeroGuess(m.pfmg);
  HYPRE_StructPFMGSetRelaxType(m.pfmg, 2);  // red-black Gauss–Seidel, symmetric
  HYPRE_StructPFMGSetNumPreRelax(m.pfmg, 1);
  HYPRE_StructPFMGSetNumPostRelax(m.pfmg, 1);
  HYPRE_StructPCGSetPrecond(m.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, m.pfmg);
  HYPRE_StructPCGSetup(m.pcg, m.a, m.b, m.x);
  m.buffer.resize(static_cast<std::size_t>(cells));
  m.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

HyprePoisson::~HyprePoisson() {
  Impl& m = *impl_;
  HYPRE_StructPCGDestroy(m.pcg);
  HYPRE_StructPFMGDestroy(m.pfmg);
  HYPRE_StructVectorDestroy(m.x);
  HYPRE_StructVectorDestroy(m.b);
  HYPRE_StructMatrixDestroy(m.a);
  HYPRE_StructStencilDestroy(m.stencil);
  HYPRE_StructGridDestroy(m.grid);
}

double HyprePoisson::setup_seconds() const { return impl_->setup_s; }

PoissonSummary HyprePoisson::Solve(Array3& rhs, Array3* phi, double tolerance) {
  Impl& m = *impl_;
  const int nx = m.n[0], ny = m.n[1], nz = m.n[2];
  // The volume-weighted mean of rhs, removed (the problem is singular).
  double s = 0, vol = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) s += m.Volume(i, j, k) * rhs(i, j, k), vol += m.Volume(i, j, k);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) rhs(i, j, k) -= s / vol;
  auto to_buffer = [&](const Array3& a, bool times_minus_volume) {
    std::size_t at = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) m.buffer[at++] = times_minus_volume ? -m.Volume(i, j, k) * a(i, j, k) : a(i, j, k);
  };
  to_buffer(rhs, true);
  HYPRE_StructVectorSetBoxValues(m.b, m.lower, m.upper, m.buffer.data());
  HYPRE_StructVectorAssemble(m.b);
  PoissonSummary summary;
  summary.cycles = 0;
  summary.initial_residual = summary.residual = m.MaxResidual(*phi, rhs);
  // ‖V r‖₂ ≤ tolerance ‖V‖₂ first (an RMS of r at the tolerance), ten times tighter while
  // max |r| is not yet below it.
  double v2 = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) v2 += m.Volume(i, j, k) * m.Volume(i, j, k);
  double absolute = tolerance * std::sqrt(v2);
  for (int pass = 0; pass < 6 && summary.residual > tolerance && summary.cycles < m.options.max_cycles; ++pass) {
    to_buffer(*phi, false);
    HYPRE_StructVectorSetBoxValues(m.x, m.lower, m.upper, m.buffer.data());
    HYPRE_StructVectorAssemble(m.x);
    HYPRE_StructPCGSetAbsoluteTol(m.pcg, absolute);
    HYPRE_StructPCGSetMaxIter(m.pcg, m.options.max_cycles - summary.cycles);
    HYPRE_StructPCGSolve(m.pcg, m.a, m.b, m.x);
    HYPRE_ClearAllErrors();  // "did not converge" is reported through our own residual
    HYPRE_Int iterations = 0;
    HYPRE_StructPCGGetNumIterations(m.pcg, &iterations);
    summary.cycles += static_cast<int>(iterations);
    HYPRE_StructVectorGetBoxValues(m.x, m.lower, m.upper, m.buffer.data());
    std::size_t at = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) (*phi)(i, j, k) = m.buffer[at++];
    summary.residual = m.MaxResidual(*phi, rhs);
    absolute *= 0.1;
  }
  summary.converged = summary.residual <= tolerance;
  // Zero mean, then periodic ghosts (also of single-cell periodic axes, as multigrid.h does).
  s = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) s += m.Volume(i, j, k) * (*phi)(i, j, k);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) (*phi)(i, j, k) -= s / vol;
  m.MaxResidual(*phi, rhs);
  return summary;
}

}  // namespace hoverlab::cfd
