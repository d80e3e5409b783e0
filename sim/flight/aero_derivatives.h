// The linearised, cycle-averaged aerodynamics of MODEL.md (the paper's Eq. 18): in the
// stroke-plane frame, with (u, w) the hinge velocity and q the pitch rate,
//
//   F_s = F_s* + D_F (u − u*, w − w*, q − q*),   M_a = M* + D_M · (u − u*, w − w*, q − q*),
//
// D_F = [X_u X_w X_q; Z_u Z_w Z_q], D_M = [M_u M_w M_q], about the hinge. The file (D.json) is
// what `hoverlab derivatives` writes (quasi-steady now, CFD later) and the reduced model reads:
//
//   {"aero": "quasi-steady", "model": "...", "reference_point": "hinge", "frame": "stroke_plane",
//    "trim": {"F_s": [Fx, Fz], "M": M},            N, N·m
//    "D_F": [[X_u, X_w, X_q], [Z_u, Z_w, Z_q]],     N/(m/s), N/(rad/s)
//    "D_M": [M_u, M_w, M_q],                        N·m/(m/s), N·m/(rad/s)
//    "deltas": {"u_m_s": 0.01, "w_m_s": 0.01, "q_rad_s": 0.01}}
#pragma once

#include <Eigen/Core>
#include <string>

namespace hoverlab {

struct AeroDerivatives {
  std::string aero = "quasi-steady";  // or "cfd"
  std::string model;                  // the model file they were computed for
  std::string reference_point = "hinge";
  std::string frame = "stroke_plane";
  Eigen::Vector2d trim_force_N = Eigen::Vector2d::Zero();  // F_s* (x_s, z_s)
  double trim_moment_Nm = 0;                               // M*, nose-up positive
  Eigen::Matrix<double, 2, 3> D_F = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Matrix<double, 1, 3> D_M = Eigen::Matrix<double, 1, 3>::Zero();
  double delta_u_m_s = 0.01, delta_w_m_s = 0.01, delta_q_rad_s = 0.01;
};

// Strict (unknown keys refused with their path); throws InputError naming the file and key.
AeroDerivatives ReadAeroDerivatives(const std::string& path);
std::string AeroDerivativesToJson(const AeroDerivatives& derivatives);

}  // namespace hoverlab
