// Force and moment of the fluid on stationary bodies by integrating pressure and shear over their
// triangulated surfaces. At each triangle centroid x_s with outward normal n, two probes at
// d₁ = 1.5 h and d₂ = 3 h along n (h the local cell size) sample p and u by trilinear
// interpolation. The wall pressure is the quadratic through both with ∂p/∂n = 0 at the wall (a
// stationary wall; Mittal et al. 2008 use the same Neumann condition),
//   p_w = (d₂² p₁ − d₁² p₂)/(d₂² − d₁²),
// and the wall shear the slope at the wall of the quadratic through u(0) = 0, u₁, u₂,
//   ∂u/∂n = (d₂² u₁ − d₁² u₂)/(d₁ d₂ (d₂ − d₁)),  tangential part only.
// Traction on the body: −p_w n + μ (∂u/∂n)_t.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"
#include "sim/model/mesh.h"

namespace hoverlab::cfd {

struct SurfaceForces {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d pressure_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // about the moment centre
};

SurfaceForces ComputeSurfaceForces(const Grid& grid, const FlowState& state, const std::vector<TriangleMesh>& bodies,
                                   double density_kg_m3, double nu_m2_s, const Eigen::Vector3d& moment_center_m);

}  // namespace hoverlab::cfd
