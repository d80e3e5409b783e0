// The 11-parameter direct linear transformation (Abdel-Aziz & Karara 1971), as DLTdv, easyWand and
// Argus use it. A camera maps a lab point X = (X, Y, Z) to image coordinates
//
//        L1 X + L2 Y + L3 Z + L4              L5 X + L6 Y + L7 Z + L8
//   u = -------------------------,     v = -------------------------,
//        L9 X + L10 Y + L11 Z + 1             L9 X + L10 Y + L11 Z + 1
//
// i.e. a 3×4 projection matrix [L1 L2 L3 L4; L5 L6 L7 L8; L9 L10 L11 1] normalised so that its
// last entry is 1. Image coordinates follow DLTdv8 (top-left origin, v down, top-left pixel centre
// at (1,1)) unless a file says otherwise; see image_origin.h.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace hoverlab {

// Whether a camera saw an image point: DLTdv writes NaN for both coordinates where it did not.
inline bool Seen(const Eigen::Vector2d& uv) { return std::isfinite(uv.x()) && std::isfinite(uv.y()); }

struct DltCamera {
  std::array<double, 11> L{};  // L1..L11 stored as L[0]..L[10]

  // The 3×4 projection matrix with P(2,3) = 1.
  Eigen::Matrix<double, 3, 4> ProjectionMatrix() const;
  static DltCamera FromProjectionMatrix(const Eigen::Matrix<double, 3, 4>& P);  // P(2,3) != 0

  Eigen::Vector2d Project(const Eigen::Vector3d& x_in_lab) const;
  // d(u,v)/d(X,Y,Z), 2×3.
  Eigen::Matrix<double, 2, 3> JacobianWrtPoint(const Eigen::Vector3d& x_in_lab) const;
  // d(u,v)/d(L1..L11), 2×11.
  Eigen::Matrix<double, 2, 11> JacobianWrtCoefficients(const Eigen::Vector3d& x_in_lab) const;
  // The denominator L9 X + L10 Y + L11 Z + 1; its sign tells on which side of the camera's
  // principal plane the point lies (the same sign as at the lab origin means the origin's side).
  double Denominator(const Eigen::Vector3d& x_in_lab) const;
};

// The projection on any scalar type, so that Ceres can differentiate through it.
template <typename T>
void ProjectDlt(const T* L, const T* x_in_lab, T* uv) {
  const T denominator = L[8] * x_in_lab[0] + L[9] * x_in_lab[1] + L[10] * x_in_lab[2] + T(1);
  uv[0] = (L[0] * x_in_lab[0] + L[1] * x_in_lab[1] + L[2] * x_in_lab[2] + L[3]) / denominator;
  uv[1] = (L[4] * x_in_lab[0] + L[5] * x_in_lab[1] + L[6] * x_in_lab[2] + L[7]) / denominator;
}

}  // namespace hoverlab
