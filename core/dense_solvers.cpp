#include "core/dense_solvers.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace hoverlab {

Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, /*computeEigenvectors=*/false).eigenvalues();
}

LeastSquaresSolution LeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  return {qr.solve(b), qr.rank()};
}

}  // namespace hoverlab
