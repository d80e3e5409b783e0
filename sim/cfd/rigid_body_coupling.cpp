#include "sim/cfd/rigid_body_coupling.h"

#include <cmath>
#include <stdexcept>

#include "sim/flight/closed_loop.h"

namespace hoverlab::cfd {
namespace {

// T_h = T_wb* + T_C of the neurosensory controller (paper Eq. 15) at a Runge–Kutta stage AHEAD
// of the last node, the stroke plane at ANGLE and RATE there; the delayed values are read from
// HISTORY as closed_loop.h reads them.
double NeurosensoryHingeTorque(const ReducedModel& model, const NeurosensoryGains<double>& gains,
                               const DelayBuffer<double>& history, double angle, double rate, double ahead_s) {
  const double delayed_rate = history.Lookup(gains.t_C_s, ahead_s, angle, rate).rate;
  const double delayed_angle = history.Lookup(gains.t_V_s, ahead_s, angle, rate).value;
  return model.trim_hinge_torque_Nm + NeurosensoryTorque(gains, delayed_rate, delayed_angle, model.stroke_plane0_rad);
}

// A flight's record: the state vector, the step count, the number of delay nodes, then their
// values and their slopes.
template <typename State>
std::vector<double> FlightRecord(const State& state, long steps, const DelayBuffer<double>& history) {
  std::vector<double> out(state.data(), state.data() + state.size());
  out.push_back(static_cast<double>(steps));
  out.push_back(static_cast<double>(history.size()));
  out.insert(out.end(), history.values().begin(), history.values().end());
  out.insert(out.end(), history.rates().begin(), history.rates().end());
  return out;
}

template <typename State>
void RestoreFlight(const std::vector<double>& record, State* state, long* steps, DelayBuffer<double>* history) {
  const std::size_t n = static_cast<std::size_t>(state->size());
  auto whole = [](double v) { return v >= 0 && v == std::floor(v) && v < 1e15; };
  if (record.size() < n + 2 || !whole(record[n]) || !whole(record[n + 1]))
    throw std::invalid_argument("the flight record does not hold this moth's state");
  const auto nodes = static_cast<std::size_t>(record[n + 1]);
  if (nodes < 1 || record.size() != n + 2 + 2 * nodes)
    throw std::invalid_argument("the flight record's delay history has the wrong length");
  for (std::size_t i = 0; i < n; ++i) (*state)[static_cast<Eigen::Index>(i)] = record[i];
  *steps = static_cast<long>(record[n]);
  *history = DelayBuffer<double>(history->step_s());
  history->Reserve(static_cast<int>(nodes));
  for (std::size_t k = 0; k < nodes; ++k) history->Push(record[n + 2 + k], record[n + 2 + nodes + k]);
}

}  // namespace

void FreeBody3Dof::Step(const Eigen::Vector2d& force_N, double moment_Nm, double dt) {
  acceleration_m_s2 = force_N / mass_kg + gravity_m_s2;
  pitch_acceleration_rad_s2 = moment_Nm / pitch_inertia_kg_m2;
  position_m += dt * velocity_m_s + 0.5 * dt * dt * acceleration_m_s2;
  velocity_m_s += dt * acceleration_m_s2;
  pitch_rad += dt * pitch_rate_rad_s + 0.5 * dt * dt * pitch_acceleration_rad_s2;
  pitch_rate_rad_s += dt * pitch_acceleration_rad_s2;
}

void FreeBody6Dof::Step(const Eigen::Vector3d& force_N, const Eigen::Vector3d& moment_Nm, double dt) {
  // Translation: as FreeBody3Dof (exact under the held force).
  acceleration_m_s2 = force_N / mass_kg + gravity_m_s2;
  position_m += dt * velocity_m_s + 0.5 * dt * dt * acceleration_m_s2;
  velocity_m_s += dt * acceleration_m_s2;
  // Rotation: y = (q, ω), RK4.
  using Rotation = Eigen::Matrix<double, 7, 1>;
  const Eigen::Matrix3d& I = inertia_in_body_kg_m2;
  const auto inverse = I.ldlt();
  auto rate = [&](const Rotation& y) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(y[0], y[1], y[2], y[3]).normalized();
    const Eigen::Vector3d w = y.tail<3>();
    Rotation dy;
    dy.head<4>() = QuaternionRate(y.head<4>(), w);
    dy.tail<3>() = inverse.solve(q.toRotationMatrix().transpose() * moment_Nm - w.cross(I * w));
    return dy;
  };
  Rotation y;
  y << lab_from_body.w(), lab_from_body.x(), lab_from_body.y(), lab_from_body.z(), angular_velocity_in_body_rad_s;
  const Rotation k1 = rate(y);
  const Rotation k2 = rate(y + (0.5 * dt) * k1);
  const Rotation k3 = rate(y + (0.5 * dt) * k2);
  const Rotation k4 = rate(y + dt * k3);
  y += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  lab_from_body = Eigen::Quaterniond(y[0], y[1], y[2], y[3]).normalized();
  angular_velocity_in_body_rad_s = y.tail<3>();
  y.head<4>() << lab_from_body.w(), lab_from_body.x(), lab_from_body.y(), lab_from_body.z();
  angular_acceleration_in_body_rad_s2 = rate(y).tail<3>();
}

RigidMotion FreeBody6Dof::Motion() const {
  RigidMotion m;
  m.rotation = lab_from_body.toRotationMatrix();
  m.origin_m = position_m;
  m.velocity_m_s = velocity_m_s;
  m.acceleration_m_s2 = acceleration_m_s2;
  // d(R ω)/dt = R (ω̇ + ω × ω) = R ω̇.
  m.angular_velocity_rad_s = m.rotation * angular_velocity_in_body_rad_s;
  m.angular_acceleration_rad_s2 = m.rotation * angular_acceleration_in_body_rad_s2;
  return m;
}

Eigen::Vector3d FreeBody6Dof::AngularMomentumInLab() const {
  return lab_from_body * (inertia_in_body_kg_m2 * angular_velocity_in_body_rad_s);
}

double FreeBody6Dof::RotationalEnergy() const {
  return 0.5 * angular_velocity_in_body_rad_s.dot(inertia_in_body_kg_m2 * angular_velocity_in_body_rad_s);
}

ReducedModel MakeCfdFlightModel(const MothModel& moth, const MassProperties& mass) {
  ReducedModel model = MakeReducedModel(moth, mass, AeroDerivatives{});
  model.trim_force_in_stroke_plane_N.setZero();
  model.trim_moment_Nm = 0;
  model.D_F.setZero();
  model.D_M.setZero();
  return model;
}

CoupledMothFlight::CoupledMothFlight(const ReducedModel& model, const ControllerSettings& controller,
                                     double initial_tilt_rad, const Eigen::Vector2d& hinge_m, double dt_s,
                                     const Eigen::Vector2d& hinge_velocity_m_s)
    : model_(model),
      type_(controller.type),
      mode_(HingeModeOf(controller.type)),
      gains_(GainsInSi(controller, model)),
      dt_s_(dt_s),
      history_(dt_s) {
  Perturbation<double> release;
  release.initial_tilt_rad = initial_tilt_rad;
  release.release_velocity_m_s = hinge_velocity_m_s;
  state_ = ClosedLoopFlight<double>::InitialState(model_, type_, release);
  state_[kHingeX] = hinge_m.x();
  state_[kHingeZ] = hinge_m.y();
  history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
}

FlightDynamics<double> CoupledMothFlight::Evaluate(const FlightState<double>& y, const HingeLoads& loads,
                                                   double ahead_s) const {
  double hinge_torque = 0;
  if (type_ == ControllerType::kNeurosensory)
    hinge_torque = NeurosensoryHingeTorque(model_, gains_, history_, y[kStrokePlane], y[kStrokePlaneRate], ahead_s);
  ExternalLoad<double> load;
  load.force_in_lab_N = loads.force_in_lab_N;
  load.moment_Nm = loads.wing_moment_Nm + loads.body_moment_Nm;
  return EvaluateFlightDynamics(model_, y, mode_, hinge_torque - loads.body_moment_Nm, load);
}

void CoupledMothFlight::Step(const HingeLoads& loads) {
  const double h = dt_s_;
  const FlightState<double> k1 = Evaluate(state_, loads, 0.0).derivative;
  const FlightState<double> k2 = Evaluate(state_ + (0.5 * h) * k1, loads, 0.5 * h).derivative;
  const FlightState<double> k3 = Evaluate(state_ + (0.5 * h) * k2, loads, 0.5 * h).derivative;
  const FlightState<double> k4 = Evaluate(state_ + h * k3, loads, h).derivative;
  state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  ++steps_;
  history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
}

std::vector<double> CoupledMothFlight::Record() const { return FlightRecord(state_, steps_, history_); }

void CoupledMothFlight::Restore(const std::vector<double>& record) {
  RestoreFlight(record, &state_, &steps_, &history_);
}

CoupledMothFlight6Dof::CoupledMothFlight6Dof(const SixDofMothModel& model, const ControllerSettings& controller,
                                             double initial_tilt_rad, const Eigen::Vector3d& hinge_m, double dt_s,
                                             const Eigen::Vector2d& hinge_velocity_m_s)
    : model_(model),
      type_(controller.type),
      mode_(HingeModeOf(controller.type)),
      gains_(GainsInSi(controller, model.planar)),
      dt_s_(dt_s),
      history_(dt_s) {
  Perturbation<double> release;
  release.initial_tilt_rad = initial_tilt_rad;
  release.release_velocity_m_s = hinge_velocity_m_s;
  const FlightState<double> planar = ClosedLoopFlight<double>::InitialState(model_.planar, type_, release);
  state_ = SixDofStateFromPlanar(planar);
  state_.segment<3>(kSixHinge) = hinge_m;
  const StrokePlanePitch beta = StrokePlanePitchOf(state_);
  history_.Push(beta.angle_rad, beta.rate_rad_s);
}

SixDofDynamics CoupledMothFlight6Dof::Evaluate(const SixDofState& y, const SixDofLoads& loads, double ahead_s) const {
  double hinge_torque = 0;
  if (type_ == ControllerType::kNeurosensory) {
    const StrokePlanePitch beta = StrokePlanePitchOf(y);
    hinge_torque = NeurosensoryHingeTorque(model_.planar, gains_, history_, beta.angle_rad, beta.rate_rad_s, ahead_s);
  }
  return EvaluateSixDofDynamics(model_, y, mode_, hinge_torque, loads);
}

void CoupledMothFlight6Dof::Step(const SixDofLoads& loads) {
  const double h = dt_s_;
  const SixDofState k1 = Evaluate(state_, loads, 0.0).derivative;
  const SixDofState k2 = Evaluate(state_ + (0.5 * h) * k1, loads, 0.5 * h).derivative;
  const SixDofState k3 = Evaluate(state_ + (0.5 * h) * k2, loads, 0.5 * h).derivative;
  const SixDofState k4 = Evaluate(state_ + h * k3, loads, h).derivative;
  state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  state_.segment<4>(kSixAttitude).normalize();
  ++steps_;
  const StrokePlanePitch beta = StrokePlanePitchOf(state_);
  history_.Push(beta.angle_rad, beta.rate_rad_s);
}

std::vector<double> CoupledMothFlight6Dof::Record() const { return FlightRecord(state_, steps_, history_); }

void CoupledMothFlight6Dof::Restore(const std::vector<double>& record) {
  RestoreFlight(record, &state_, &steps_, &history_);
}

}  // namespace hoverlab::cfd
