// The flying moth in the flow: the time loop that couples the flow solver (projection.h), the
// moving immersed parts (moving_body.h, moth_bodies.h) and, for a free moth, the two-body flight
// dynamics with its controller (rigid_body_coupling.h). One step from tⁿ to tⁿ⁺¹:
//   1. free moth: the flight state advances under the fluid loads of tⁿ (explicit coupling; the
//      longitudinal CoupledMothFlight, or CoupledMothFlight6Dof with the body free in space);
//   2. body, stroke plane and wings are placed at tⁿ⁺¹ (wings by the prescribed kinematics
//      relative to the stroke plane), fresh points are filled;
//   3. the flow takes its step with the parts' velocities on the ghost points;
//   4. the loads of tⁿ⁺¹ are integrated over the parts' surfaces (moving_surface_forces.h), with
//      moments about the hinge.
// A fixed moth holds body and stroke plane at the hover posture (plus the initial tilt); a
// prescribed one moves steadily from there (PrescribedPlacement).
#pragma once

#include <memory>
#include <vector>

#include "sim/cfd/moth_case.h"
#include "sim/cfd/moving_body.h"
#include "sim/cfd/projection.h"
#include "sim/cfd/rigid_body_coupling.h"
#include "sim/cfd/surface_forces.h"
#include "sim/model/moth_model.h"

namespace hoverlab::cfd {

// Moving bodies use the non-incremental projection (CfdOptions::incremental_pressure = false).
// The incremental form carries φⁿ of the old placement into the predictor at points that change
// side (a fresh point would need a pressure as well as a velocity); with it the fixed-body hover
// case diverged within 40 steps (measured), and the oscillating sphere's force was noisier.
CfdOptions ForMovingBodies(CfdOptions options);

// The placement of a moth that is not free at time T_S: hinge at hinge_m + v τ, body and stroke
// plane at their hover angles (plus the initial tilt) + q τ, τ = t − motion_start_s, rates v and
// q, no accelerations (v = 0, q = 0 for a fixed moth).
MothPlacement PrescribedPlacement(const MothModel& model, const MothCfdSetup& setup, double time_s);

struct MothStepRecord {
  StepStats flow;
  PlacementStats placement;
  double time_s = 0;
  SurfaceForces parts[3];                             // body, left wing, right wing; lab frame, moments about the hinge
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // all parts
  HingeLoads loads;                                   // what the flight dynamics receive
  SixDofLoads loads6;                                 // the same loads in 3D (what the 6DoF moth receives)
  MothPlacement placement_now;
  double control_torque_Nm = 0;  // T_C (free moth), 0 when fixed
  // For the control-volume check of the loads (momentum_balance.h): the walls' pressure force on
  // the fluid and the momentum of the fluid outside the parts.
  Eigen::Vector3d wall_force_on_fluid_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d fluid_momentum_Ns = Eigen::Vector3d::Zero();
};

class MothFlow {
 public:
  // Not owned: MODEL must outlive this object.
  MothFlow(const Grid& grid, const Boundaries& bc, const CfdOptions& options, const MothModel& model,
           const MothCfdSetup& setup);

  // Places the moth at t = 0 and projects the current (initial) field.
  StepStats Start();
  MothStepRecord Step();

  // What a checkpoint needs beyond the flow field (checkpoint.h) to continue bit for bit: the
  // kind of motion, and for a free moth the loads its current placement was derived from and the
  // flight's record (CoupledMothFlight::Record).
  std::vector<double> MotionRecord() const;
  // Instead of Start: continues from STATE (a checkpoint's field at step n) and RECORD (MotionRecord
  // at that step). Places the moth at tⁿ as the interrupted run had placed it and measures the
  // loads again; the next Step is then the uninterrupted run's next step, bit for bit. Throws
  // std::invalid_argument when RECORD is not of this case's kind of motion.
  MothStepRecord Resume(FlowState state, const std::vector<double>& record);

  FlowSolver& solver() { return solver_; }
  const FlowSolver& solver() const { return solver_; }
  const MovingGhostCells& bodies() const { return *bodies_; }
  const MothPlacement& placement() const { return placement_; }
  double weight_N() const { return model_.total_mass_kg * model_.gravity_m_s2; }
  // ρ Σ u dV of the fluid outside the parts as they are placed now (momentum_balance.h): what Step
  // records as fluid_momentum_Ns, for the state Start or Resume left.
  Eigen::Vector3d FluidMomentumNs() const;

 private:
  MothPlacement PlacementOf(const FlightState<double>& y, const FlightState<double>& derivative) const;
  MothStepRecord Measure(const StepStats& flow, const PlacementStats& placement);

  const MothModel& model_;
  MothCfdSetup setup_;
  FlowSolver solver_;
  std::unique_ptr<MovingGhostCells> bodies_;
  std::unique_ptr<CoupledMothFlight> flight_;
  std::unique_ptr<CoupledMothFlight6Dof> flight6_;  // instead of flight_ when the case asks for dof 6
  MothPlacement placement_;
  HingeLoads loads_;
  SixDofLoads loads6_;
  // The loads the free moth's last step was taken under (its placement's accelerations).
  HingeLoads placement_loads_;
  SixDofLoads placement_loads6_;
};

}  // namespace hoverlab::cfd
