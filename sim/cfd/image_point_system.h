// The ghost-point and fresh-point equations of the ghost-cell method (ghost_cells.h for bodies at
// rest, moving_body.h for moving parts) as one small sparse linear system per velocity component:
//   u_i + Σ_m a_im u(n_im) = b_i     for every point i of the system,
// ghost point GP:  a = w, the trilinear weights at its image point IP, b = 2 u_wall(BI)
//                  (u_GP = 2 u_BI − u_IP, Mittal et al. 2008, §2.2);
// fresh point F:   a = −λ w, the weights at the point P on its normal, b = (1 − λ) u_wall(BI)
//                  (u_F = u_wall + λ (u_P − u_wall), §2.4).
// A node n_im that is not a point of the system holds a known value (fluid, or deeper inside a
// body, set before). Points whose stencils hold other points of the system couple: at a lone
// plate two cells thick the coupling is acyclic, in the moth (body and wing roots a few cells
// across at 24³–64³) it forms cycles with a Jacobi spectral radius up to 0.7–0.8.
//
// The system is solved, not swept a fixed number of times: Gauss–Seidel sweeps in the order of the
// points' array indices (so the result does not depend on the order the rows are given in) from
// the values in the array, until the largest update is below the tolerance. A Gauss–Seidel sweep
// leaves row i a residual Σ_{j>i} a_ij Δu_j, at most Σ_j |a_ij| ≤ 1 times that update, so the
// stopping test bounds the residual. The Jacobi matrix of these rows has non-negative weights and
// row sums (Σ_others w)/(1 + w_self) ≤ 1 (ghosts; (λ Σ_others w)/(1 − λ w_self) < 1 fresh), so the
// sweeps converge unless a set of ghosts sees only each other with no weight on themselves; if
// they have not converged after the cap, the system is solved directly (sparse LU), so the
// returned values satisfy the equations to the tolerance or round-off (a singular system, which
// the geometry should not produce, keeps the swept values and its summary says so).
#pragma once

#include <cstddef>
#include <vector>

namespace hoverlab::cfd {

// A point with several nearest surface points about as far (moving_body.h: the mirror images of
// one on a mirror plane, of one symmetric part or of mirror-image parts; two parts' surfaces; a
// thin plate's two faces) gets a weighted mean of their equations, so that mirror-image geometry gives mirror-image
// equations whatever the order of the parts or of their triangles. At most this many.
inline constexpr int kMaxTies = 4;

// One equation: u(index) + Σ_m coef[m] u(nodes[m]) = rhs (a node may be the point itself; the
// nodes of one trilinear stencil per tied surface point, unused ones with coefficient 0).
struct ImagePointRow {
  static constexpr int kMaxNodes = 8 * kMaxTies;
  std::ptrdiff_t index = 0;
  std::ptrdiff_t nodes[kMaxNodes] = {};
  double coef[kMaxNodes] = {};
  double rhs = 0;
};

struct ImagePointSolveOptions {
  // Relative to the largest |value| or |right side| of the system (m/s for velocities).
  double relative_tolerance = 1e-12;
  int max_sweeps = 200;  // then the sparse LU solve
};

struct ImagePointSolveSummary {
  int sweeps = 0;
  bool direct = false;          // the sweeps hit the cap and the sparse LU solved the system
  double residual = -1;         // max_i |u_i + Σ a u − b| after the solve (m/s); −1: not solved
  bool converged = false;
};

// u_GP + Σ w u = 2 u_wall, and u_F − λ Σ w u = (1 − λ) u_wall: the rows of a ghost and of a fresh
// point from the trilinear stencil (NODES, WEIGHTS) at its image point or at P.
ImagePointRow GhostRow(std::ptrdiff_t index, const std::ptrdiff_t nodes[8], const double weights[8], double wall_velocity);
ImagePointRow FreshRow(std::ptrdiff_t index, const std::ptrdiff_t nodes[8], const double weights[8], double wall_velocity,
                       double lambda);
// Σ_t WEIGHTS[t] ROWS[t] / Σ_t WEIGHTS[t] of COUNT (1 to kMaxTies) one-stencil rows of the same point.
ImagePointRow MeanRow(const ImagePointRow* rows, const double* weights, int count);

class ImagePointSystem {
 public:
  ImagePointSystem() = default;
  explicit ImagePointSystem(std::vector<ImagePointRow> rows);

  // Solves for the system's points of V in place, the other nodes read as known values.
  ImagePointSolveSummary Solve(double* v, const ImagePointSolveOptions& options = {}) const;
  // max_i |u_i + Σ_m a_im u(n_im) − b_i| at the values of V.
  double Residual(const double* v) const;
  // Power iteration on |J|, J the Jacobi matrix of the system (its spectral radius is the
  // asymptotic contraction per Jacobi sweep; with J ≥ 0 and a radius below one, Gauss–Seidel
  // contracts faster, Stein–Rosenberg).
  double JacobiSpectralRadius(int iterations = 300) const;
  // Rows whose weight on other points of the system is at least their diagonal (not strictly
  // diagonally dominant).
  long WeakRows() const;
  long size() const { return static_cast<long>(index_.size()); }
  long coupled_rows() const;

 private:
  // Row i (in index order): diag_[i] u_i + Σ coupled (slot, coef) + Σ known (array index, coef) = rhs_[i].
  std::vector<std::ptrdiff_t> index_;
  std::vector<double> diag_, rhs_;
  std::vector<int> coupled_begin_, coupled_slot_;
  std::vector<double> coupled_coef_;
  std::vector<int> known_begin_;
  std::vector<std::ptrdiff_t> known_node_;
  std::vector<double> known_coef_;

  void SolveDirect(const std::vector<double>& b, std::vector<double>* x) const;
};

}  // namespace hoverlab::cfd
