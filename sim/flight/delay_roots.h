// The rightmost characteristic root of a linear delay system
//
//   ẏ(t) = A0 y(t) + Σ_k B_k C_k y(t − τ_k),     Δ(s) = s I − A0 − Σ_k B_k C_k e^{−s τ_k},  det Δ(s) = 0,
//
// an independent check of the simulated stability maps (MODEL.md). Method: pseudospectral
// collocation of the infinitesimal generator (Breda, Maset & Vermiglio 2005, SIAM J Sci Comput
// 27:482). Each delay term keeps the history of its own outputs z_k = C_k y only, on the N_k + 1
// Chebyshev extremal points θ_j = τ_k (cos(jπ/N_k) − 1)/2 of [−τ_k, 0]; z_k(θ_0 = 0) = C_k y ties it
// to the present and z_k(θ_N = −τ_k) feeds back:
//
//   ẏ = A0 y + Σ_k B_k Z_k,N,     Ż_k,j = (2/τ_k) Σ_i D_ji Z_k,i   (j = 1 … N_k, D the Chebyshev
//                                                                    differentiation matrix),
//
// whose eigenvalues converge spectrally to the roots. N_k grows with τ_k times the system's
// spectral scale. The rightmost eigenvalues are then refined by Newton's method on det Δ(s),
// s ← s − 1/tr(Δ(s)⁻¹ Δ'(s)), Δ' = I + Σ_k τ_k B_k C_k e^{−s τ_k}, so that the root returned solves the
// exact characteristic equation to round-off, whatever the collocation's resolution.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <limits>
#include <vector>

namespace hoverlab {

struct DelayTerm {
  double delay_s = 0;
  Eigen::MatrixXd B;  // n × p
  Eigen::MatrixXd C;  // p × n
};

struct LinearDelaySystem {
  Eigen::MatrixXd A0;  // n × n
  std::vector<DelayTerm> terms;
};

struct RootOptions {
  int min_nodes = 8;              // N_k at least
  int max_nodes = 96;             // and at most
  double nodes_per_radian = 0.5;  // N_k ≈ min_nodes + this × τ_k × spectral scale
  int candidates = 8;             // rightmost eigenvalues (Im ≥ 0) refined by Newton
  int newton_iterations = 30;
};

struct CharacteristicRoot {
  std::complex<double> root{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  bool refined = false;  // Newton converged on det Δ = 0
  int matrix_size = 0;   // of the collocated generator
  double growth_rate_per_s() const { return root.real(); }
};

// Δ(s).
Eigen::MatrixXcd CharacteristicMatrix(const LinearDelaySystem& system, std::complex<double> s);
// The collocated generator (for inspection and tests).
Eigen::MatrixXd CollocatedGenerator(const LinearDelaySystem& system, const RootOptions& options = {});
CharacteristicRoot RightmostRoot(const LinearDelaySystem& system, const RootOptions& options = {});

}  // namespace hoverlab
