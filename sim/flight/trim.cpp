#include "sim/flight/trim.h"

#include <ceres/ceres.h>

#include <cmath>

#include "sim/model/mass_properties.h"

namespace hoverlab {
namespace {

Eigen::Vector2d Rotate(double theta, const Eigen::Vector2d& v) {
  return {std::cos(theta) * v.x() - std::sin(theta) * v.y(), std::sin(theta) * v.x() + std::cos(theta) * v.y()};
}

struct TrimResidual {
  const MothModel* base;
  const TrimOptions* options;
  bool operator()(double const* const* blocks, double* residuals) const {
    MothModel model = *base;
    for (std::size_t i = 0; i < model.trim_parameters.size(); ++i) model.Parameter(model.trim_parameters[i]) = blocks[0][i];
    const Eigen::Vector3d q = TrimQuantities(model, *options);
    const double weight = model.total_mass_kg * model.gravity_m_s2;
    residuals[0] = q.x() / weight;
    residuals[1] = (q.y() - weight) / weight;
    residuals[2] = q.z() / (weight * model.wing.length_m);
    return true;
  }
};

}  // namespace

Eigen::Vector3d TrimQuantities(const MothModel& model, const TrimOptions& options) {
  const WingLoads mean = CycleMeanLoads(model, BodyMotion{}, options.cycle_samples, options.aero);
  return HoverTrimQuantities(model, Eigen::Vector2d(mean.force_N.x(), mean.force_N.z()), mean.pitch_moment_Nm());
}

Eigen::Vector3d HoverTrimQuantities(const MothModel& model, const Eigen::Vector2d& force_s_N, double hinge_moment_Nm) {
  const Eigen::Vector2d force_lab = Rotate(model.stroke_plane_rad, force_s_N);
  const MassProperties mp = ComputeMassProperties(model);
  const double m = mp.body_mass_kg + mp.wing_pair_mass_kg;
  const Eigen::Vector2d hinge_from_cm =
      -(mp.body_mass_kg * Rotate(model.body_pitch_rad, mp.body_com_in_body_m) +
        mp.wing_pair_mass_kg * Rotate(model.stroke_plane_rad, mp.wing_pair_com_in_stroke_plane_m)) /
      m;
  // Pitch moments are invariant under the planar rotation, so the hinge moment carries over.
  const double moment_cm = hinge_moment_Nm + hinge_from_cm.x() * force_lab.y() - hinge_from_cm.y() * force_lab.x();
  return {force_lab.x(), force_lab.y(), moment_cm};
}

MothModel Trim(const MothModel& model, const TrimOptions& options, TrimSummary* summary) {
  const std::size_t n = model.trim_parameters.size();
  std::vector<double> parameters;
  for (const auto& name : model.trim_parameters) parameters.push_back(model.Parameter(name));
  summary->initial_parameters = parameters;
  summary->weight_N = model.total_mass_kg * model.gravity_m_s2;
  MothModel trimmed = model;
  if (n > 0) {
    ceres::Problem problem;
    auto* dynamic =
        new ceres::DynamicNumericDiffCostFunction<TrimResidual, ceres::CENTRAL>(new TrimResidual{&model, &options});
    dynamic->AddParameterBlock(static_cast<int>(n));
    dynamic->SetNumResiduals(3);
    problem.AddResidualBlock(dynamic, nullptr, parameters.data());
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options.max_iterations;
    solver.function_tolerance = 1e-16;
    solver.parameter_tolerance = 1e-14;
    solver.gradient_tolerance = 1e-20;
    ceres::Solver::Summary result;
    ceres::Solve(solver, &problem, &result);
    summary->iterations = static_cast<int>(result.iterations.size());
    summary->report = std::string(ceres::TerminationTypeToString(result.termination_type));
    for (std::size_t i = 0; i < n; ++i) trimmed.Parameter(model.trim_parameters[i]) = parameters[i];
  }
  summary->final_parameters = parameters;
  const Eigen::Vector3d q = TrimQuantities(trimmed, options);
  summary->mean_force_lab_N = q.head<2>();
  summary->mean_moment_cm_Nm = q.z();
  const double weight = summary->weight_N;
  summary->converged = std::abs(q.x()) <= options.tolerance * weight &&
                       std::abs(q.y() - weight) <= options.tolerance * weight &&
                       std::abs(q.z()) <= options.tolerance * weight * model.wing.length_m;
  return trimmed;
}

}  // namespace hoverlab
