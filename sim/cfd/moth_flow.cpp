#include "sim/cfd/moth_flow.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/cfd/momentum_balance.h"
#include "sim/cfd/moving_surface_forces.h"
#include "sim/model/mass_properties.h"

namespace hoverlab::cfd {

CfdOptions ForMovingBodies(CfdOptions options) {
  options.incremental_pressure = false;
  return options;
}

MothFlow::MothFlow(const Grid& grid, const Boundaries& bc, const CfdOptions& options, const MothModel& model,
                   const MothCfdSetup& setup)
    : model_(model), setup_(setup), solver_(grid, bc, ForMovingBodies(options)) {
  MothMeshOptions mesh = setup.mesh;
  mesh.wing_thickness_m = setup.WingThickness(grid);
  bodies_ = std::make_unique<MovingGhostCells>(grid, MakeMothParts(model, mesh));
  solver_.SetMovingBoundary(bodies_.get());
  const double tilt = setup.initial_tilt_deg * std::numbers::pi / 180;
  if (setup.motion == MothCfdSetup::Motion::kFree && setup.dof == 6) {
    const MassProperties mass = ComputeMassProperties(model);
    flight6_ = std::make_unique<CoupledMothFlight6Dof>(MakeSixDofMothModel(MakeCfdFlightModel(model, mass), mass),
                                                       setup.controller, tilt, setup.hinge_m, options.dt_s,
                                                       setup.velocity_m_s);
    placement_ = SixDofMothPlacement(flight6_->state(), flight6_->Evaluate(loads6_).derivative);
  } else if (setup.motion == MothCfdSetup::Motion::kFree) {
    flight_ =
        std::make_unique<CoupledMothFlight>(MakeCfdFlightModel(model, ComputeMassProperties(model)), setup.controller,
                                            tilt, Eigen::Vector2d(setup.hinge_m.x(), setup.hinge_m.z()), options.dt_s,
                                            setup.velocity_m_s);
    placement_ = PlacementOf(flight_->state(), flight_->Evaluate(loads_).derivative);
  } else {
    placement_ = PrescribedPlacement(model, setup, 0);
  }
}

MothPlacement PrescribedPlacement(const MothModel& model, const MothCfdSetup& setup, double time_s) {
  const bool moving = setup.motion == MothCfdSetup::Motion::kPrescribed;
  const Eigen::Vector2d v = moving ? setup.velocity_m_s : Eigen::Vector2d::Zero();
  const double q = moving ? setup.pitch_rate_rad_s : 0.0;
  const double tilt = setup.initial_tilt_deg * std::numbers::pi / 180;
  const double tau = moving ? time_s - setup.motion_start_s : 0.0;
  MothPlacement p;
  p.hinge_m = setup.hinge_m + Eigen::Vector3d(v.x(), 0, v.y()) * tau;
  p.hinge_velocity_m_s = v;
  p.body_pitch_rad = model.body_pitch_rad + tilt + q * tau;
  p.body_pitch_rate_rad_s = q;
  p.stroke_plane_rad = model.stroke_plane_rad + tilt + q * tau;
  p.stroke_plane_rate_rad_s = q;
  return p;
}

MothPlacement MothFlow::PlacementOf(const FlightState<double>& y, const FlightState<double>& dy) const {
  return LongitudinalMothPlacement(y, dy, setup_.hinge_m.y());
}

StepStats MothFlow::Start() {
  const PlacementStats placement = bodies_->Place(MothPartMotions(model_, placement_, solver_.time_s()), nullptr);
  const StepStats stats = solver_.Project();
  const MothStepRecord record = Measure(stats, placement);
  loads_ = record.loads;
  loads6_ = record.loads6;
  return stats;
}

MothStepRecord MothFlow::Step() {
  // tⁿ⁺¹ as the solver will state it after the step ((n + 1) dt, not tⁿ + dt, which differs in the
  // last bit): a restart (Resume) places the parts at exactly the time the interrupted run did.
  const double t_next = static_cast<double>(solver_.state().step + 1) * solver_.options().dt_s;
  double control_torque = 0;
  if (flight_) {
    flight_->Step(loads_);
    placement_loads_ = loads_;
    const FlightDynamics<double> dynamics = flight_->Evaluate(loads_);
    placement_ = PlacementOf(flight_->state(), dynamics.derivative);
    control_torque = flight_->ControlTorque(dynamics, loads_);
  } else if (flight6_) {
    flight6_->Step(loads6_);
    placement_loads6_ = loads6_;
    const SixDofDynamics dynamics = flight6_->Evaluate(loads6_);
    placement_ = SixDofMothPlacement(flight6_->state(), dynamics.derivative);
    control_torque = flight6_->ControlTorque(dynamics);
  } else {
    placement_ = PrescribedPlacement(model_, setup_, t_next);
  }
  const PlacementStats placement = bodies_->Place(MothPartMotions(model_, placement_, t_next), &solver_.state());
  const StepStats flow = solver_.Step();
  MothStepRecord record = Measure(flow, placement);
  record.control_torque_Nm = control_torque;
  loads_ = record.loads;
  loads6_ = record.loads6;
  return record;
}

namespace {

// The first entry of a motion record: which kind of moth wrote it.
enum class RecordKind { kHeld = 1, kFree3Dof = 3, kFree6Dof = 6 };

void Append(std::vector<double>* out, const Eigen::VectorXd& v) { out->insert(out->end(), v.data(), v.data() + v.size()); }

}  // namespace

std::vector<double> MothFlow::MotionRecord() const {
  std::vector<double> out;
  if (flight_) {
    out.push_back(static_cast<double>(RecordKind::kFree3Dof));
    Append(&out, placement_loads_.force_in_lab_N);
    out.push_back(placement_loads_.wing_moment_Nm);
    out.push_back(placement_loads_.body_moment_Nm);
    const std::vector<double> flight = flight_->Record();
    out.insert(out.end(), flight.begin(), flight.end());
  } else if (flight6_) {
    out.push_back(static_cast<double>(RecordKind::kFree6Dof));
    Append(&out, placement_loads6_.force_in_lab_N);
    Append(&out, placement_loads6_.body_moment_in_lab_Nm);
    Append(&out, placement_loads6_.wing_moment_in_lab_Nm);
    const std::vector<double> flight = flight6_->Record();
    out.insert(out.end(), flight.begin(), flight.end());
  } else {
    out.push_back(static_cast<double>(RecordKind::kHeld));  // the placement is a function of time
  }
  return out;
}

MothStepRecord MothFlow::Resume(FlowState state, const std::vector<double>& record) {
  const RecordKind kind = flight_ ? RecordKind::kFree3Dof : flight6_ ? RecordKind::kFree6Dof : RecordKind::kHeld;
  const std::size_t loads = kind == RecordKind::kFree3Dof ? 4 : kind == RecordKind::kFree6Dof ? 9 : 0;
  if (record.empty() || record[0] != static_cast<double>(kind) || (kind == RecordKind::kHeld && record.size() != 1) ||
      record.size() < 1 + loads)
    throw std::invalid_argument(
        "its motion record is not of this case's moth (held fixed or prescribed, free in 3DoF, free in 6DoF)");
  const std::vector<double> flight(record.begin() + 1 + static_cast<std::ptrdiff_t>(loads), record.end());
  solver_.state() = std::move(state);
  const double* l = record.data() + 1;
  if (flight_) {
    placement_loads_.force_in_lab_N = Eigen::Vector2d(l[0], l[1]);
    placement_loads_.wing_moment_Nm = l[2];
    placement_loads_.body_moment_Nm = l[3];
    flight_->Restore(flight);
    if (flight_->time_s() != solver_.time_s())
      throw std::invalid_argument("its flight record and its flow field are of different steps");
    placement_ = PlacementOf(flight_->state(), flight_->Evaluate(placement_loads_).derivative);
  } else if (flight6_) {
    placement_loads6_.force_in_lab_N = Eigen::Vector3d(l[0], l[1], l[2]);
    placement_loads6_.body_moment_in_lab_Nm = Eigen::Vector3d(l[3], l[4], l[5]);
    placement_loads6_.wing_moment_in_lab_Nm = Eigen::Vector3d(l[6], l[7], l[8]);
    flight6_->Restore(flight);
    if (flight6_->time_s() != solver_.time_s())
      throw std::invalid_argument("its flight record and its flow field are of different steps");
    placement_ = SixDofMothPlacement(flight6_->state(), flight6_->Evaluate(placement_loads6_).derivative);
  } else {
    placement_ = PrescribedPlacement(model_, setup_, solver_.time_s());
  }
  // No fresh points: the field already holds them, as the interrupted run had filled them.
  const PlacementStats placement = bodies_->Place(MothPartMotions(model_, placement_, solver_.time_s()), nullptr);
  MothStepRecord r = Measure(StepStats{}, placement);
  loads_ = r.loads;
  loads6_ = r.loads6;
  return r;
}

MothStepRecord MothFlow::Measure(const StepStats& flow, const PlacementStats& placement) {
  MothStepRecord r;
  r.flow = flow;
  r.placement = placement;
  r.time_s = solver_.time_s();
  r.placement_now = placement_;
  const CfdOptions& o = solver_.options();
  const std::vector<SurfaceForces> parts =
      ComputeMovingSurfaceForces(solver_.grid(), solver_.state(), bodies_->surfaces_in_lab(), bodies_->motions(),
                                 o.density_kg_m3, o.kinematic_viscosity_m2_s, placement_.hinge_m);
  for (int k = 0; k < 3; ++k) {
    r.parts[k] = parts[k];
    r.force_N += parts[k].force_N;
  }
  r.loads.force_in_lab_N = Eigen::Vector2d(r.force_N.x(), r.force_N.z());
  // Nose-up pitch turns x towards z: a rotation about −y.
  r.loads.body_moment_Nm = -parts[kMothBody].moment_Nm.y();
  r.loads.wing_moment_Nm = -(parts[kMothLeftWing].moment_Nm.y() + parts[kMothRightWing].moment_Nm.y());
  r.loads6.force_in_lab_N = r.force_N;
  r.loads6.body_moment_in_lab_Nm = parts[kMothBody].moment_Nm;
  r.loads6.wing_moment_in_lab_Nm = parts[kMothLeftWing].moment_Nm + parts[kMothRightWing].moment_Nm;
  r.wall_force_on_fluid_N =
      WallPressureForceOnFluid(solver_.grid(), solver_.boundaries(), solver_.state(), o.density_kg_m3);
  r.fluid_momentum_Ns = FluidMomentumNs();
  return r;
}

Eigen::Vector3d MothFlow::FluidMomentumNs() const {
  const std::vector<std::uint8_t>* solid[3] = {&bodies_->solid(0), &bodies_->solid(1), &bodies_->solid(2)};
  return FluidMomentum(solver_.grid(), solver_.state(), solid, solver_.options().density_kg_m3);
}

}  // namespace hoverlab::cfd
