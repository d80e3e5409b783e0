#include "calib/triangulation.h"

#include <Eigen/Dense>
#include <cassert>
#include <cmath>
#include <limits>

namespace hoverlab {
namespace {

// Σ over seen cameras of the squared reprojection error.
double SumSquaredReprojection(std::span<const DltCamera> cameras, std::span<const Eigen::Vector2d> uv_px,
                              const Eigen::Vector3d& x) {
  double sum = 0;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    if (!Seen(uv_px[c])) continue;
    sum += (cameras[c].Project(x) - uv_px[c]).squaredNorm();
  }
  return sum;
}

Eigen::Vector3d RefineByGaussNewton(std::span<const DltCamera> cameras, std::span<const Eigen::Vector2d> uv_px,
                                    Eigen::Vector3d x, int max_iterations) {
  double cost = SumSquaredReprojection(cameras, uv_px, x);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!Seen(uv_px[c])) continue;
      const Eigen::Matrix<double, 2, 3> J = cameras[c].JacobianWrtPoint(x);
      const Eigen::Vector2d r = cameras[c].Project(x) - uv_px[c];
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    const Eigen::Vector3d step = -JtJ.ldlt().solve(Jtr);
    const Eigen::Vector3d candidate = x + step;
    const double candidate_cost = SumSquaredReprojection(cameras, uv_px, candidate);
    if (!(candidate_cost <= cost)) break;  // also stops on NaN
    x = candidate;
    cost = candidate_cost;
    if (step.norm() <= 1e-14 * (1.0 + x.norm())) break;
  }
  return x;
}

}  // namespace

TriangulatedPoint Triangulate(std::span<const DltCamera> cameras, std::span<const Eigen::Vector2d> uv_px,
                              const TriangulationOptions& options) {
  assert(cameras.size() == uv_px.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Normal equations AᵀA X = Aᵀb of the 2n×3 system, accumulated row by row: no allocation, and
  // a 3×3 solve, which is what makes millions of points per second possible.
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  int used = 0;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Eigen::Vector2d& uv = uv_px[c];
    if (!Seen(uv)) continue;
    const auto& L = cameras[c].L;
    const Eigen::Vector3d row_u(uv.x() * L[8] - L[0], uv.x() * L[9] - L[1], uv.x() * L[10] - L[2]);
    const Eigen::Vector3d row_v(uv.y() * L[8] - L[4], uv.y() * L[9] - L[5], uv.y() * L[10] - L[6]);
    AtA.noalias() += row_u * row_u.transpose() + row_v * row_v.transpose();
    Atb += row_u * (L[3] - uv.x()) + row_v * (L[7] - uv.y());
    ++used;
  }
  TriangulatedPoint point{Eigen::Vector3d::Constant(nan), nan, used};
  if (used < 2) return point;
  Eigen::Matrix3d inverse;
  bool invertible = false;
  AtA.computeInverseWithCheck(inverse, invertible, 0.0);
  if (!invertible) return point;  // rays in one plane through both centres: no single solution
  point.x_in_lab = inverse * Atb;
  if (options.refine) point.x_in_lab = RefineByGaussNewton(cameras, uv_px, point.x_in_lab, options.max_refine_iterations);
  point.residual_px = std::sqrt(SumSquaredReprojection(cameras, uv_px, point.x_in_lab) / (2.0 * used - 3.0));
  return point;
}

}  // namespace hoverlab
