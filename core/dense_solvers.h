// Eigen's dense decompositions behind plain functions, compiled once here. Eigen's solvers are
// templates, so every translation unit that names one compiles it afresh: the general eigensolver
// costs 10–13 s of an -O3 compile and 19–28 s of the sanitizer build's, the column-pivoting QR
// 8 and 14 s (GCC 12, one TU each, 2026-12-14). Code that needs one of these calls it from here.
#pragma once

#include <Eigen/Core>
#include <complex>

namespace hoverlab {

// The eigenvalues of a square real matrix (Eigen::EigenSolver, no eigenvectors), in its order.
Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& a);

// The least-squares solution of a x = b by column-pivoting Householder QR, and the rank the
// decomposition found (Eigen's default threshold).
struct LeastSquaresSolution {
  Eigen::VectorXd x;
  Eigen::Index rank = 0;
};
LeastSquaresSolution LeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace hoverlab
