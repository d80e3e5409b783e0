// Conditions on the six faces of the box, for the staggered velocity. The normal component lives on
// the boundary face itself and is prescribed there (walls, inflow, the velocity patch) or advanced
// by the convective outflow equation ∂u_n/∂t + U_c ∂u_n/∂n = 0 (Orlanski 1976 with a fixed
// U_c, the mean outflow speed). Tangential components live half a cell inside; their ghost value
// is 2·u_b − u_0 (so the linear interpolant equals u_b on the face) or u_0 at an outflow. The
// pressure sees only zero normal gradients (the projection keeps prescribed normal velocities),
// which requires zero net boundary flux: the outflow takes a uniform correction that balances it.
#pragma once

#include <Eigen/Core>
#include <string>

#include "sim/cfd/array3.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

enum class BoundaryType { kPeriodic, kWall, kInflow, kOutflow, kVelocityPatch };

// A circular patch of prescribed normal velocity on an otherwise no-slip face: the jet of a
// vortex-ring generator. Its speed follows a waveform in time.
struct VelocityPatch {
  enum class Waveform { kStep, kHalfSine };
  double center_m[2] = {0, 0};  // the face's two tangential coordinates in axis order (x face: y, z)
  double radius_m = 0;
  double peak_velocity_m_s = 0;  // into the domain
  double start_s = 0, duration_s = 0;
  Waveform waveform = Waveform::kHalfSine;
  // kStep: the peak on [start, start + duration); kHalfSine: peak·sin(π(t − start)/duration) there.
  double Speed(double t_s) const;
};

struct FaceBoundary {
  BoundaryType type = BoundaryType::kWall;
  // kWall: the wall's (tangential) velocity, a moving lid; kInflow: the inflow velocity.
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  VelocityPatch patch;
};

// Faces in the order x_min, x_max, y_min, y_max, z_min, z_max: face f is on axis f / 2.
struct Boundaries {
  FaceBoundary face[6];
  // Throws InputError when the conditions do not fit GRID (periodic on one side only, ...).
  void Check(const Grid& grid) const;
  bool HasOutflow() const;
};

const char* FaceName(int face);

// Prescribed normal velocities at time T (outflow faces untouched).
void SetBoundaryNormalVelocity(const Grid& grid, const Boundaries& bc, double t_s, Array3 vel[3]);
// The convective outflow step for outflow faces, in place, from the current (time-n) values.
void AdvanceOutflow(const Grid& grid, const Boundaries& bc, double dt_s, Array3 vel[3]);
// Makes the net boundary volume flux zero by a uniform change of the outflow velocity; returns the
// imbalance it removed, m³/s.
double BalanceOutflow(const Grid& grid, const Boundaries& bc, Array3 vel[3]);
// Periodic copies and tangential ghosts.
void FillVelocityGhosts(const Grid& grid, const Boundaries& bc, Array3 vel[3]);
// Net volume flux out of the box, m³/s.
double NetOutflux(const Grid& grid, const Array3 vel[3]);

}  // namespace hoverlab::cfd
