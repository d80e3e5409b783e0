#include "sim/flight/delay_roots.h"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/dense_solvers.h"

namespace hoverlab {
namespace {

// Trefethen's cheb: points x_j = cos(jπ/N) and the differentiation matrix on them.
Eigen::MatrixXd ChebyshevDifferentiation(int N, Eigen::VectorXd* x) {
  x->resize(N + 1);
  for (int j = 0; j <= N; ++j) (*x)[j] = std::cos(std::numbers::pi * j / N);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(N + 1, N + 1);
  auto c = [N](int i) { return (i == 0 || i == N ? 2.0 : 1.0) * (i % 2 == 0 ? 1.0 : -1.0); };
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= N; ++j) {
      if (i != j) D(i, j) = c(i) / c(j) / ((*x)[i] - (*x)[j]);
    }
    D(i, i) = -D.row(i).sum();  // rows of a differentiation matrix sum to zero
  }
  return D;
}

// Delays of zero act at once; the rest get a history.
struct Split {
  Eigen::MatrixXd A;
  std::vector<const DelayTerm*> delayed;
};

Split SplitTerms(const LinearDelaySystem& system) {
  Split split{system.A0, {}};
  for (const DelayTerm& term : system.terms) {
    assert(term.delay_s >= 0 && term.B.rows() == system.A0.rows() && term.C.cols() == system.A0.cols());
    if (term.delay_s > 0) {
      split.delayed.push_back(&term);
    } else {
      split.A += term.B * term.C;
    }
  }
  return split;
}

int NodesFor(const DelayTerm& term, double spectral_scale, const RootOptions& options) {
  const double wanted = options.min_nodes + options.nodes_per_radian * term.delay_s * spectral_scale;
  return static_cast<int>(std::clamp(std::ceil(wanted), double(options.min_nodes), double(options.max_nodes)));
}

// The spectral scale: the largest |eigenvalue| with every delay set to zero or dropped.
double SpectralScale(const LinearDelaySystem& system) {
  Eigen::MatrixXd undelayed = system.A0;
  for (const DelayTerm& term : system.terms) undelayed += term.B * term.C;
  const double a = Eigenvalues(undelayed).cwiseAbs().maxCoeff();
  const double b = Eigenvalues(system.A0).cwiseAbs().maxCoeff();
  return std::max(a, b);
}

}  // namespace

Eigen::MatrixXcd CharacteristicMatrix(const LinearDelaySystem& system, std::complex<double> s) {
  const int n = static_cast<int>(system.A0.rows());
  Eigen::MatrixXcd delta = s * Eigen::MatrixXcd::Identity(n, n) - system.A0.cast<std::complex<double>>();
  for (const DelayTerm& term : system.terms) {
    delta -= std::exp(-s * term.delay_s) * (term.B * term.C).cast<std::complex<double>>();
  }
  return delta;
}

Eigen::MatrixXd CollocatedGenerator(const LinearDelaySystem& system, const RootOptions& options) {
  const Split split = SplitTerms(system);
  const int n = static_cast<int>(system.A0.rows());
  const double scale = split.delayed.empty() ? 0.0 : SpectralScale(system);
  std::vector<int> nodes;
  int size = n;
  for (const DelayTerm* term : split.delayed) {
    nodes.push_back(NodesFor(*term, scale, options));
    size += nodes.back() * static_cast<int>(term->C.rows());
  }
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(size, size);
  G.topLeftCorner(n, n) = split.A;
  int offset = n;
  for (std::size_t k = 0; k < split.delayed.size(); ++k) {
    const DelayTerm& term = *split.delayed[k];
    const int N = nodes[k], p = static_cast<int>(term.C.rows());
    Eigen::VectorXd x;
    const Eigen::MatrixXd D = ChebyshevDifferentiation(N, &x) * (2.0 / term.delay_s);
    // Z_k,j sits at offset + (j − 1) p; Z_k,N = z(−τ_k) feeds ẏ.
    G.block(0, offset + (N - 1) * p, n, p) += term.B;
    for (int j = 1; j <= N; ++j) {
      const int row = offset + (j - 1) * p;
      G.block(row, 0, p, n) += D(j, 0) * term.C;
      for (int i = 1; i <= N; ++i) {
        G.block(row, offset + (i - 1) * p, p, p) += D(j, i) * Eigen::MatrixXd::Identity(p, p);
      }
    }
    offset += N * p;
  }
  return G;
}

CharacteristicRoot RightmostRoot(const LinearDelaySystem& system, const RootOptions& options) {
  const Eigen::MatrixXd G = CollocatedGenerator(system, options);
  const Eigen::VectorXcd eigenvalues = Eigenvalues(G);
  std::vector<std::complex<double>> candidates;
  for (const auto& e : eigenvalues) {
    if (e.imag() >= 0) candidates.push_back(e);
  }
  std::sort(candidates.begin(), candidates.end(), [](auto a, auto b) { return a.real() > b.real(); });
  if (static_cast<int>(candidates.size()) > options.candidates) candidates.resize(options.candidates);

  CharacteristicRoot best;
  best.matrix_size = static_cast<int>(G.rows());
  const int n = static_cast<int>(system.A0.rows());
  for (std::complex<double> s : candidates) {
    bool converged = false;
    double last_step = std::numeric_limits<double>::infinity();
    for (int it = 0; it < options.newton_iterations && std::isfinite(s.real()); ++it) {
      Eigen::MatrixXcd derivative = Eigen::MatrixXcd::Identity(n, n);
      for (const DelayTerm& term : system.terms) {
        derivative += (term.delay_s * std::exp(-s * term.delay_s)) * (term.B * term.C).cast<std::complex<double>>();
      }
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(CharacteristicMatrix(system, s));
      const std::complex<double> log_derivative = lu.solve(derivative).trace();
      if (!std::isfinite(std::abs(log_derivative))) {
        // Δ(s) singular to working precision: a root, if Newton was already closing in on it.
        converged = last_step <= 1e-6 * (1.0 + std::abs(s));
        break;
      }
      const std::complex<double> step = 1.0 / log_derivative;
      s -= step;
      last_step = std::abs(step);
      if (last_step <= 1e-12 * (1.0 + std::abs(s))) {
        converged = true;
        break;
      }
    }
    if (!converged) continue;
    if (std::abs(s.imag()) < 1e-9 * (1.0 + std::abs(s))) s = {s.real(), 0.0};
    if (!best.refined || s.real() > best.root.real()) {
      best.root = {s.real(), std::abs(s.imag())};
      best.refined = true;
    }
  }
  if (!best.refined && !candidates.empty()) best.root = candidates.front();  // collocation only
  return best;
}

}  // namespace hoverlab
