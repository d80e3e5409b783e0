#include "calib/pinhole.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "core/input_error.h"

namespace hoverlab {

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << principal_distance_px, skew_px, principal_point_px.x(),  //
      0.0, principal_distance_px * aspect_ratio, principal_point_px.y(),  //
      0.0, 0.0, 1.0;
  return k;
}

PinholeCamera PinholeFromDlt(const DltCamera& dlt) {
  const Eigen::Matrix<double, 3, 4> P = dlt.ProjectionMatrix();
  const Eigen::Matrix3d M = P.leftCols<3>();
  Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
  if (!lu.isInvertible()) {
    throw InputError("DLT coefficients describe no finite camera centre (L1..L3, L5..L7, L9..L11 singular)");
  }
  PinholeCamera pinhole;
  pinhole.center_in_lab = -lu.solve(P.col(3));

  // RQ decomposition M = U Q from a QR decomposition of the row-reversed transpose:
  // with J the exchange matrix, (J M)ᵀ = Q0 R0 gives M = (J R0ᵀ J)(J Q0ᵀ).
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 2) = J(1, 1) = J(2, 0) = 1.0;
  Eigen::HouseholderQR<Eigen::Matrix3d> qr((J * M).transpose());
  const Eigen::Matrix3d Q0 = qr.householderQ();
  const Eigen::Matrix3d R0 = Q0.transpose() * (J * M).transpose();
  Eigen::Matrix3d U = J * R0.transpose() * J;
  Eigen::Matrix3d Q = J * Q0.transpose();
  // Make U's diagonal positive (U D, D Q with D = diag(±1), D² = I) ...
  for (int i = 0; i < 3; ++i) {
    if (U(i, i) < 0) {
      U.col(i) *= -1.0;
      Q.row(i) *= -1.0;
    }
  }
  // ... and Q a proper rotation; the overall sign goes into the scale of P, which the DLT's
  // normalisation (P(2,3) = 1) removes anyway.
  if (Q.determinant() < 0) Q *= -1.0;
  U /= U(2, 2);
  pinhole.cam_from_lab = Q;
  pinhole.principal_distance_px = U(0, 0);
  pinhole.aspect_ratio = U(1, 1) / U(0, 0);
  pinhole.skew_px = U(0, 1);
  pinhole.principal_point_px = Eigen::Vector2d(U(0, 2), U(1, 2));
  return pinhole;
}

PinholeCamera AimPinhole(const Eigen::Vector3d& center, const Eigen::Vector3d& target, const Eigen::Vector3d& up_hint,
                         double f_px, const Eigen::Vector2d& principal_point_px) {
  const Eigen::Vector3d z = (target - center).normalized();
  const Eigen::Vector3d x = z.cross(up_hint).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                     // image down
  PinholeCamera pinhole;
  pinhole.center_in_lab = center;
  pinhole.cam_from_lab.row(0) = x.transpose();
  pinhole.cam_from_lab.row(1) = y.transpose();
  pinhole.cam_from_lab.row(2) = z.transpose();
  pinhole.principal_distance_px = f_px;
  pinhole.principal_point_px = principal_point_px;
  return pinhole;
}

DltCamera DltFromPinhole(const PinholeCamera& pinhole) {
  Eigen::Matrix<double, 3, 4> extrinsic;
  extrinsic.leftCols<3>() = pinhole.cam_from_lab;
  extrinsic.col(3) = pinhole.cam_from_lab_translation();
  return DltCamera::FromProjectionMatrix(pinhole.K() * extrinsic);
}

}  // namespace hoverlab
