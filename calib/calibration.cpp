#include "calib/calibration.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dense_solvers.h"
#include "core/input_error.h"

namespace hoverlab {
namespace {

// The reprojection residual of one object point, for the refinement.
struct ReprojectionResidual {
  Eigen::Vector3d x_in_lab;
  Eigen::Vector2d observed_px;

  template <typename T>
  bool operator()(const T* L, T* residual) const {
    const T x[3] = {T(x_in_lab.x()), T(x_in_lab.y()), T(x_in_lab.z())};
    T uv[2];
    ProjectDlt(L, x, uv);
    residual[0] = uv[0] - T(observed_px.x());
    residual[1] = uv[1] - T(observed_px.y());
    return true;
  }
};

void CheckGeometry(const std::vector<Eigen::Vector3d>& points, double coplanar_tolerance) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  // Eigenvalues ascending; their square roots are the spreads along the principal axes.
  const Eigen::Vector3d spread = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  if (spread(2) == 0) throw InputError("all calibration points coincide");
  if (spread(1) <= coplanar_tolerance * spread(2)) {
    throw InputError("calibration points are collinear; the 11-parameter DLT needs at least 6 non-coplanar points");
  }
  if (spread(0) <= coplanar_tolerance * spread(2)) {
    throw InputError(
        "calibration points are coplanar (thickness " + std::to_string(spread(0) / spread(2)) +
        " of their extent); the 11-parameter DLT needs points off a single plane");
  }
}

}  // namespace

void CalibrationOptions::Check() const {
  if (!(outlier_sigmas > 0)) throw InputError("outlier_sigmas: expected a positive number");
  if (!(outlier_floor_px >= 0)) throw InputError("outlier_floor_px: expected a number >= 0");
  if (!(coplanar_tolerance > 0 && coplanar_tolerance < 1)) {
    throw InputError("coplanar_tolerance: expected a number in (0, 1)");
  }
}

void ComputeCalibrationErrors(const std::vector<Eigen::Vector3d>& object,
                              const std::vector<Eigen::Vector2d>& image,
                              const CalibrationOptions& options, CalibrationResult* result) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result->point_error_px.assign(object.size(), nan);
  result->outlier.assign(object.size(), false);
  double sum_squared = 0;
  std::vector<double> errors;
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (!Seen(image[i])) continue;
    const Eigen::Vector2d d = result->camera.Project(object[i]) - image[i];
    sum_squared += d.squaredNorm();
    result->point_error_px[i] = d.norm();
    errors.push_back(d.norm());
  }
  result->points_used = static_cast<int>(errors.size());
  result->rms_per_coordinate_px =
      errors.empty() ? nan : std::sqrt(sum_squared / (2.0 * static_cast<double>(errors.size())));
  if (errors.empty()) return;
  std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
  const double median = errors[errors.size() / 2];
  const double sigma = median / std::sqrt(2.0 * std::log(2.0));
  const double threshold = std::max(options.outlier_sigmas * sigma, options.outlier_floor_px);
  for (std::size_t i = 0; i < object.size(); ++i) {
    result->outlier[i] = std::isfinite(result->point_error_px[i]) && result->point_error_px[i] > threshold;
  }
}

CalibrationResult CalibrateCamera(const std::vector<Eigen::Vector3d>& object,
                                  const std::vector<Eigen::Vector2d>& image,
                                  const CalibrationOptions& options) {
  options.Check();
  if (object.size() != image.size()) {
    throw InputError("object has " + std::to_string(object.size()) + " points but the image has " +
                     std::to_string(image.size()));
  }
  std::vector<Eigen::Vector3d> used_object;
  std::vector<Eigen::Vector2d> used_image;
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (!object[i].allFinite()) throw InputError("object point " + std::to_string(i + 1) + " is not finite");
    if (Seen(image[i])) {
      used_object.push_back(object[i]);
      used_image.push_back(image[i]);
    }
  }
  const std::size_t n = used_object.size();
  if (n < 6) {
    throw InputError("only " + std::to_string(n) +
                     " calibration points are digitized; the 11-parameter DLT needs at least 6 non-coplanar points");
  }
  CheckGeometry(used_object, options.coplanar_tolerance);

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * static_cast<Eigen::Index>(n), 11);
  Eigen::VectorXd b(2 * static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& X = used_object[i];
    const double u = used_image[i].x(), v = used_image[i].y();
    const auto r = static_cast<Eigen::Index>(2 * i);
    A.block<1, 3>(r, 0) = X.transpose();
    A(r, 3) = 1;
    A.block<1, 3>(r, 8) = -u * X.transpose();
    A.block<1, 3>(r + 1, 4) = X.transpose();
    A(r + 1, 7) = 1;
    A.block<1, 3>(r + 1, 8) = -v * X.transpose();
    b(r) = u;
    b(r + 1) = v;
  }
  const LeastSquaresSolution solution = LeastSquares(A, b);
  if (solution.rank < 11) {
    throw InputError("calibration points do not determine the 11 DLT parameters (rank " +
                     std::to_string(solution.rank) + " of 11); add points spread through the volume");
  }
  const Eigen::VectorXd& L = solution.x;

  CalibrationResult result;
  for (int k = 0; k < 11; ++k) result.camera.L[k] = L(k);
  result.refinement_report = "not refined";
  if (options.refine) {
    ceres::Problem problem;
    for (std::size_t i = 0; i < n; ++i) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, 11>(
                                   new ReprojectionResidual{used_object[i], used_image[i]}),
                               nullptr, result.camera.L.data());
    }
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::DENSE_QR;
    solver_options.max_num_iterations = 100;
    solver_options.function_tolerance = 1e-14;
    solver_options.parameter_tolerance = 1e-14;
    solver_options.gradient_tolerance = 1e-16;
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    result.refined = summary.IsSolutionUsable();
    result.refinement_report = std::string(ceres::TerminationTypeToString(summary.termination_type)) + " after " +
                               std::to_string(summary.iterations.size()) + " iterations";
    if (!result.refined) {
      for (int k = 0; k < 11; ++k) result.camera.L[k] = L(k);
    }
  }
  ComputeCalibrationErrors(object, image, options, &result);
  return result;
}

}  // namespace hoverlab
