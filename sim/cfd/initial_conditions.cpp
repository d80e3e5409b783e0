#include "sim/cfd/initial_conditions.h"

#include <cmath>

namespace hoverlab::cfd {

Eigen::Vector3d PointPosition(const Grid& grid, int c, int i, int j, int k) {
  const int idx[3] = {i, j, k};
  Eigen::Vector3d x;
  for (int d = 0; d < 3; ++d) x[d] = c == d ? grid.axis[d].face(idx[d]) : grid.axis[d].center(idx[d]);
  return x;
}

void TaylorGreen::Set(const Grid& grid, double t_s, FlowState* state) const {
  const double k = wavenumber_1_m, u0 = velocity_m_s, f = std::exp(-2 * nu_m2_s * k * k * t_s);
  const double x0 = grid.axis[0].face(0), y0 = grid.axis[1].face(0);
  for (int c = 0; c < 4; ++c) {
    Array3& a = c < 3 ? state->vel[c] : state->phi;
    for (int kk = 0; kk < a.n(2); ++kk)
      for (int j = 0; j < a.n(1); ++j)
        for (int i = 0; i < a.n(0); ++i) {
          const Eigen::Vector3d x = PointPosition(grid, c, i, j, kk);
          const double kx = k * (x[0] - x0), ky = k * (x[1] - y0);
          double value = 0;
          if (c == 0) value = -u0 * std::cos(kx) * std::sin(ky) * f;
          if (c == 1) value = u0 * std::sin(kx) * std::cos(ky) * f;
          if (c == 3) value = -0.25 * u0 * u0 * (std::cos(2 * kx) + std::cos(2 * ky)) * f * f;
          a(i, j, kk) = value;
        }
  }
}

void SetUniformVelocity(const Grid& grid, const Eigen::Vector3d& velocity_m_s, FlowState* state) {
  (void)grid;
  for (int c = 0; c < 3; ++c) state->vel[c].Fill(velocity_m_s[c]);
}

}  // namespace hoverlab::cfd
