#include "calib/dlt.h"

#include <cassert>
#include <cmath>

namespace hoverlab {

Eigen::Matrix<double, 3, 4> DltCamera::ProjectionMatrix() const {
  Eigen::Matrix<double, 3, 4> P;
  P << L[0], L[1], L[2], L[3],  //
      L[4], L[5], L[6], L[7],   //
      L[8], L[9], L[10], 1.0;
  return P;
}

DltCamera DltCamera::FromProjectionMatrix(const Eigen::Matrix<double, 3, 4>& P) {
  assert(P(2, 3) != 0.0 && "a DLT cannot represent a camera whose principal plane holds the origin");
  const Eigen::Matrix<double, 3, 4> normalised = P / P(2, 3);
  DltCamera camera;
  for (int i = 0; i < 4; ++i) {
    camera.L[i] = normalised(0, i);
    camera.L[4 + i] = normalised(1, i);
  }
  for (int i = 0; i < 3; ++i) camera.L[8 + i] = normalised(2, i);
  return camera;
}

double DltCamera::Denominator(const Eigen::Vector3d& x) const {
  return L[8] * x.x() + L[9] * x.y() + L[10] * x.z() + 1.0;
}

Eigen::Vector2d DltCamera::Project(const Eigen::Vector3d& x_in_lab) const {
  Eigen::Vector2d uv;
  ProjectDlt(L.data(), x_in_lab.data(), uv.data());
  return uv;
}

Eigen::Matrix<double, 2, 3> DltCamera::JacobianWrtPoint(const Eigen::Vector3d& x) const {
  // u = a/d with a = L1 X + L2 Y + L3 Z + L4: du/dX = (L1 − u L9)/d, and so on.
  const double d = Denominator(x);
  const Eigen::Vector2d uv = Project(x);
  Eigen::Matrix<double, 2, 3> J;
  for (int k = 0; k < 3; ++k) {
    J(0, k) = (L[k] - uv.x() * L[8 + k]) / d;
    J(1, k) = (L[4 + k] - uv.y() * L[8 + k]) / d;
  }
  return J;
}

Eigen::Matrix<double, 2, 11> DltCamera::JacobianWrtCoefficients(const Eigen::Vector3d& x) const {
  const double d = Denominator(x);
  const Eigen::Vector2d uv = Project(x);
  Eigen::Matrix<double, 2, 11> J = Eigen::Matrix<double, 2, 11>::Zero();
  const double xh[4] = {x.x(), x.y(), x.z(), 1.0};
  for (int k = 0; k < 4; ++k) {
    J(0, k) = xh[k] / d;
    J(1, 4 + k) = xh[k] / d;
  }
  for (int k = 0; k < 3; ++k) {
    J(0, 8 + k) = -uv.x() * xh[k] / d;
    J(1, 8 + k) = -uv.y() * xh[k] / d;
  }
  return J;
}

}  // namespace hoverlab
