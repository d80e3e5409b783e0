// Force and moment of the fluid on stationary bodies by integrating pressure and shear over their
// triangulated surfaces. At each triangle centroid x_s with outward normal n, probes at
// d_m = 1.5 m h (m = 1, 2, 3; h the local cell size, so the nearest probe's trilinear stencil
// reaches at most the first layer of ghost points) along n sample p and u by trilinear
// interpolation. The wall pressure is the quadratic through the first two with ∂p/∂n = 0 at the
// wall (a stationary wall; Mittal et al. 2008 use the same Neumann condition),
//   p_w = (d₂² p₁ − d₁² p₂)/(d₂² − d₁²),
// and the wall shear the slope at the wall of the cubic through u(0) = 0, u₁, u₂, u₃,
//   ∂u/∂n = (18 u₁ − 9 u₂ + 2 u₃)/(9 h),  tangential part only.
// The cubic, not a quadratic: at h = D/20 and Re 100 the boundary layer is about two cells thick,
// and the quadratic's slope falls with the probe distance (C_D 1.049, 1.022, 0.996 for probe pairs
// at (1, 2), (1.5, 3), (2, 4) h on the sphere case), while the cubic's moves by 0.6 % (1.070,
// 1.064) and agrees with a control-volume momentum balance of the same field (1.05–1.065).
// Traction on the body: −p_w n + μ (∂u/∂n)_t.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"
#include "sim/cfd/location_grid.h"
#include "sim/model/mesh.h"

namespace hoverlab::cfd {

struct SurfaceForces {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d pressure_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // about the moment centre
};

// The traction at one surface sample by the probe formulas above: PRESSURE = −p_w n and SHEAR =
// μ (∂u/∂n)_t, both per unit area. A moving wall (moving_surface_forces.h) passes its velocity,
// which the cubic is taken relative to, and its normal acceleration, which sets ∂p/∂n there.
struct Traction {
  Eigen::Vector3d pressure_Pa, shear_Pa;
};

class WallProbes {
 public:
  // Not owned: STATE must outlive this object.
  WallProbes(const Grid& grid, const FlowState& state, double density_kg_m3, double nu_m2_s);
  // At XS with outward normal N and local cell size H.
  Traction At(const Eigen::Vector3d& xs, const Eigen::Vector3d& n, double h,
              const Eigen::Vector3d& wall_velocity_m_s = Eigen::Vector3d::Zero(),
              double wall_normal_acceleration_m_s2 = 0) const;

 private:
  struct Sample {
    Eigen::Vector3d velocity;
    double phi;
  };
  // u and φ at X, trilinear.
  Sample SampleAt(const Eigen::Vector3d& x) const;

  const FlowState& state_;
  LocationGrid locations_[4];
  AxisLocator faces_[3];  // the faces of each axis, for the one search of a sample's cell
  double density_kg_m3_, mu_;
};

// The probe spacing near X: the cube root of the volume of the cell holding X (an axis of one
// cell, a 2D slab's, counts as the mean of the others' widths there).
double LocalCellSize(const Grid& grid, const Eigen::Vector3d& x);

SurfaceForces ComputeSurfaceForces(const Grid& grid, const FlowState& state, const std::vector<TriangleMesh>& bodies,
                                   double density_kg_m3, double nu_m2_s, const Eigen::Vector3d& moment_center_m);

}  // namespace hoverlab::cfd
