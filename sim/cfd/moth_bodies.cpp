#include "sim/cfd/moth_bodies.h"

#include <Eigen/Geometry>
#include <cmath>

#include "sim/model/mass_properties.h"
#include "sim/model/moth_meshes.h"

namespace hoverlab::cfd {
namespace {

const Eigen::Matrix3d kMirrorY = Eigen::Vector3d(1, -1, 1).asDiagonal();

// stroke_from_left_wing at time T (rotation and root).
RigidMotion LeftWingPose(const MothModel& model, double t) {
  const double T = model.period_s;
  const WingAxes axes = LeftWingAxes(model.kinematics.positional.Value(t, T), model.kinematics.elevation.Value(t, T),
                                     model.kinematics.feathering.Value(t, T));
  RigidMotion m;
  m.rotation.col(0) = axes.chord;
  m.rotation.col(1) = axes.span;
  m.rotation.col(2) = axes.chord.cross(axes.span);
  m.origin_m = Eigen::Vector3d(0, model.wing.root_offset_m, 0);
  return m;
}

RigidMotion Mirrored(const RigidMotion& m) {
  RigidMotion r = m;
  r.rotation = kMirrorY * m.rotation * kMirrorY;
  r.origin_m = kMirrorY * m.origin_m;
  return r;
}

}  // namespace

std::vector<TriangleMesh> MakeMothParts(const MothModel& model, const MothMeshOptions& options) {
  MothModel thick = model;
  thick.wing.thickness_m = options.wing_thickness_m;
  TriangleMesh body = BodyMesh(model, options.body_stations, options.body_ring);
  TriangleMesh left = WingMesh(thick, options.wing_stations);
  left.name = "left_wing";
  TriangleMesh right = left;
  right.name = "right_wing";
  for (auto& v : right.vertices) v = kMirrorY * v;
  for (auto& t : right.triangles) std::swap(t[1], t[2]);
  return {std::move(body), std::move(left), std::move(right)};
}

RigidMotion PitchedFrameMotion(const Eigen::Vector3d& origin_m, const Eigen::Vector2d& velocity_m_s,
                               const Eigen::Vector2d& acceleration_m_s2, double theta, double rate, double accel) {
  RigidMotion m;
  m.rotation = PitchRotation(theta);
  m.origin_m = origin_m;
  m.velocity_m_s = Eigen::Vector3d(velocity_m_s.x(), 0, velocity_m_s.y());
  m.acceleration_m_s2 = Eigen::Vector3d(acceleration_m_s2.x(), 0, acceleration_m_s2.y());
  m.angular_velocity_rad_s = Eigen::Vector3d(0, -rate, 0);
  m.angular_acceleration_rad_s2 = Eigen::Vector3d(0, -accel, 0);
  return m;
}

std::vector<RigidMotion> MothPartMotions(const MothModel& model, const MothPlacement& p, double t) {
  const RigidMotion body =
      p.body_frame ? *p.body_frame
                   : PitchedFrameMotion(p.hinge_m, p.hinge_velocity_m_s, p.hinge_acceleration_m_s2, p.body_pitch_rad,
                                        p.body_pitch_rate_rad_s, p.body_pitch_acceleration_rad_s2);
  const RigidMotion stroke =
      p.stroke_frame ? *p.stroke_frame
                     : PitchedFrameMotion(p.hinge_m, p.hinge_velocity_m_s, p.hinge_acceleration_m_s2,
                                          p.stroke_plane_rad, p.stroke_plane_rate_rad_s,
                                          p.stroke_plane_acceleration_rad_s2);
  // Derivatives of the prescribed kinematics by central differences, h = 1e-4 T (rigid_motion.h).
  const double h = 1e-4 * model.period_s;
  const RigidMotion left = DifferentiatePose([&](double s) { return LeftWingPose(model, s); }, t, h);
  const RigidMotion right = DifferentiatePose([&](double s) { return Mirrored(LeftWingPose(model, s)); }, t, h);
  return {body, Compose(stroke, left), Compose(stroke, right)};
}

MothPlacement LongitudinalMothPlacement(const FlightState<double>& y, const FlightState<double>& dy,
                                        double hinge_y_m) {
  MothPlacement p;
  p.hinge_m = Eigen::Vector3d(y[kHingeX], hinge_y_m, y[kHingeZ]);
  p.hinge_velocity_m_s = Eigen::Vector2d(y[kHingeXRate], y[kHingeZRate]);
  p.hinge_acceleration_m_s2 = Eigen::Vector2d(dy[kHingeXRate], dy[kHingeZRate]);
  p.body_pitch_rad = y[kBodyPitch];
  p.body_pitch_rate_rad_s = y[kBodyPitchRate];
  p.body_pitch_acceleration_rad_s2 = dy[kBodyPitchRate];
  p.stroke_plane_rad = y[kStrokePlane];
  p.stroke_plane_rate_rad_s = y[kStrokePlaneRate];
  p.stroke_plane_acceleration_rad_s2 = dy[kStrokePlaneRate];
  return p;
}

MothPlacement SixDofMothPlacement(const SixDofState& y, const SixDofState& dy) {
  MothPlacement p;
  RigidMotion body;
  body.rotation = AttitudeOf(y).toRotationMatrix();
  body.origin_m = y.segment<3>(kSixHinge);
  body.velocity_m_s = y.segment<3>(kSixHingeVelocity);
  body.acceleration_m_s2 = dy.segment<3>(kSixHingeVelocity);
  body.angular_velocity_rad_s = body.rotation * y.segment<3>(kSixAngularVelocity);
  body.angular_acceleration_rad_s2 = body.rotation * dy.segment<3>(kSixAngularVelocity);
  // The stroke plane pitched by φ relative to the body (body_from_stroke = P(φ)).
  const RigidMotion hinge = PitchedFrameMotion(Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                               y[kSixHingeAngle], y[kSixHingeAngleRate], dy[kSixHingeAngleRate]);
  p.body_frame = body;
  p.stroke_frame = Compose(body, hinge);
  // The longitudinal report: hinge, and the pitch (DESIGN.md §3) of each frame's x axis with its rate.
  p.hinge_m = body.origin_m;
  p.hinge_velocity_m_s = Eigen::Vector2d(body.velocity_m_s.x(), body.velocity_m_s.z());
  p.hinge_acceleration_m_s2 = Eigen::Vector2d(body.acceleration_m_s2.x(), body.acceleration_m_s2.z());
  auto pitch = [](const RigidMotion& m, double* angle, double* rate) {
    const Eigen::Vector3d a = m.rotation.col(0), a_dot = m.angular_velocity_rad_s.cross(a);
    const double horizontal = std::hypot(a.x(), a.y());
    *angle = std::atan2(a.z(), horizontal);
    *rate = a_dot.z() / horizontal;
  };
  pitch(body, &p.body_pitch_rad, &p.body_pitch_rate_rad_s);
  pitch(*p.stroke_frame, &p.stroke_plane_rad, &p.stroke_plane_rate_rad_s);
  return p;
}

}  // namespace hoverlab::cfd
