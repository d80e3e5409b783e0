#include "tracking/wing_angles.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/dense_solvers.h"
#include "tracking/gap_filling.h"

namespace hoverlab {

Eigen::Matrix3d BodyFromLab(const Eigen::Vector3d& abdomen_to_head_in_lab) {
  const Eigen::Vector3d x = abdomen_to_head_in_lab.normalized();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x).normalized();
  Eigen::Matrix3d body_from_lab;
  body_from_lab.row(0) = x.transpose();
  body_from_lab.row(1) = y.transpose();
  body_from_lab.row(2) = x.cross(y).transpose();
  return body_from_lab;
}

HingeFit FitHinge(const std::vector<Eigen::Vector3d>& tip, const std::vector<Eigen::Vector3d>& abdomen,
                  const std::vector<Eigen::Vector3d>& head) {
  // 2 p·c + (R² − |c|²) = |p|², linear in (c, k = R² − |c|²).
  std::vector<Eigen::Vector3d> p;
  for (std::size_t k = 0; k < tip.size(); ++k) {
    if (!IsFinite(tip[k]) || !IsFinite(abdomen[k]) || !IsFinite(head[k])) continue;
    p.push_back(BodyFromLab(head[k] - abdomen[k]) * (tip[k] - abdomen[k]));
  }
  HingeFit fit;
  if (p.size() < 10) return fit;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : p) centroid += q;
  centroid /= static_cast<double>(p.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& q : p) scatter += (q - centroid) * (q - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d spread = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  if (!(spread(1) > 0)) return fit;

  if (spread(0) > 0.05 * spread(2)) {
    // The tip leaves its mean plane (elevation changes): the sphere is determined.
    Eigen::MatrixXd A(p.size(), 4);
    Eigen::VectorXd b(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d q = p[i] - centroid;  // centred for conditioning
      A.row(static_cast<Eigen::Index>(i)) << 2 * q.x(), 2 * q.y(), 2 * q.z(), 1.0;
      b(static_cast<Eigen::Index>(i)) = q.squaredNorm();
    }
    const Eigen::Vector4d solution = LeastSquares(A, b).x;
    fit.hinge_in_body = centroid + solution.head<3>();
    fit.tip_radius = std::sqrt(std::max(0.0, solution(3) + solution.head<3>().squaredNorm()));
  } else {
    // A (nearly) planar sweep lies on many spheres: take the circle in the mean plane, i.e.
    // assume the hinge lies in the plane of the tip's path.
    const Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
    Eigen::MatrixXd A(p.size(), 3);
    Eigen::VectorXd b(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d q = p[i] - centroid;
      const double x = q.dot(e1), y = q.dot(e2);
      A.row(static_cast<Eigen::Index>(i)) << 2 * x, 2 * y, 1.0;
      b(static_cast<Eigen::Index>(i)) = x * x + y * y;
    }
    const Eigen::Vector3d solution = LeastSquares(A, b).x;
    fit.hinge_in_body = centroid + solution(0) * e1 + solution(1) * e2;
    fit.tip_radius = std::sqrt(std::max(0.0, solution(2) + solution(0) * solution(0) + solution(1) * solution(1)));
  }
  double sum = 0;
  for (const auto& q : p) sum += std::pow((q - fit.hinge_in_body).norm() - fit.tip_radius, 2);
  fit.rms_misfit = std::sqrt(sum / static_cast<double>(p.size()));
  fit.ok = fit.tip_radius > 0 && fit.hinge_in_body.allFinite();
  return fit;
}

WingAngles ComputeWingAngles(const Eigen::Vector3d& tip_in_lab, const Eigen::Vector3d& hinge_in_lab,
                             double stroke_plane_rad, double side) {
  const Eigen::Vector3d r = tip_in_lab - hinge_in_lab;
  const Eigen::Vector3d d(std::cos(stroke_plane_rad), 0, std::sin(stroke_plane_rad));
  const Eigen::Vector3d n(-std::sin(stroke_plane_rad), 0, std::cos(stroke_plane_rad));
  return {std::atan2(r.dot(d), side * r.y()), std::asin(std::clamp(r.dot(n) / r.norm(), -1.0, 1.0))};
}

}  // namespace hoverlab
