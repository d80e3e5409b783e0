#include "sim/flight/delay_roots.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <numbers>

#include "core/dense_solvers.h"
#include "sim/flight/linearisation.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

// ẋ = −a x(t − τ).
LinearDelaySystem Hayes(double a, double tau) {
  LinearDelaySystem system;
  system.A0 = Eigen::MatrixXd::Zero(1, 1);
  system.terms.push_back({tau, Eigen::MatrixXd::Ones(1, 1), -a * Eigen::MatrixXd::Ones(1, 1)});
  return system;
}

TEST(DelayRootsTest, ScalarDelayEquationOnItsStabilityBoundary) {
  // s + a e^{−sτ} = 0 has the roots ±i a exactly when a τ = π/2.
  const double tau = 0.04, a = std::numbers::pi / 2 / tau;
  const CharacteristicRoot r = RightmostRoot(Hayes(a, tau));
  ASSERT_TRUE(r.refined);
  EXPECT_NEAR(r.root.real(), 0.0, 1e-12 * a);
  EXPECT_NEAR(r.root.imag(), a, 1e-12 * a);
}

TEST(DelayRootsTest, ScalarDelayEquationRealRootIsLambertW) {
  // For a τ < 1/e the rightmost root is real: s = W₀(−a τ)/τ (Lambert W, principal branch).
  const double tau = 0.1, a = 2.0;
  double w = -0.25;  // Newton on w e^w = −a τ
  for (int i = 0; i < 50; ++i) w -= (w * std::exp(w) + a * tau) / (std::exp(w) * (1 + w));
  const CharacteristicRoot r = RightmostRoot(Hayes(a, tau));
  ASSERT_TRUE(r.refined);
  EXPECT_NEAR(r.root.real(), w / tau, 1e-12);
  EXPECT_EQ(r.root.imag(), 0.0);
}

TEST(DelayRootsTest, WithoutDelaysTheRootsAreEigenvalues) {
  Eigen::MatrixXd A(3, 3);
  A << -1, 2, 0, -3, -1, 1, 0, 0.5, -4;
  LinearDelaySystem system{A, {{0.0, Eigen::MatrixXd::Identity(3, 3), 0.1 * Eigen::MatrixXd::Identity(3, 3)}}};
  const Eigen::VectorXcd e = Eigenvalues(A + 0.1 * Eigen::MatrixXd::Identity(3, 3));
  double rightmost = -1e300;
  for (const auto& x : e) rightmost = std::max(rightmost, x.real());
  const CharacteristicRoot r = RightmostRoot(system);
  EXPECT_NEAR(r.root.real(), rightmost, 1e-12);
  EXPECT_EQ(r.matrix_size, 3);
}

TEST(DelayRootsTest, MothRootsSolveTheCharacteristicEquationAndDoNotMoveWithResolution) {
  // Cells across both of the study's maps, including the longest visual latency: the root returned
  // makes Δ(s) singular, and a collocation three times finer finds the same rightmost root.
  const ReducedModel model = testing::DefaultReducedModel();
  RootOptions fine;
  fine.min_nodes = 30;
  fine.nodes_per_radian = 2.0;
  fine.max_nodes = 300;
  fine.candidates = 20;
  const ControllerSettings cells[] = {
      {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0},  {ControllerType::kNeurosensory, 0.29, 4.35, 0.1, 1.0},
      {ControllerType::kNeurosensory, 0.02, 0.3, 0.1, 1.0}, {ControllerType::kNeurosensory, 0.2, 0.1, 1.0, 20.0},
      {ControllerType::kNeurosensory, 0.2, 0.1, 0.17, 7.5}, {ControllerType::kNeurosensory, 0.2, 0.1, 0.0, 0.0}};
  for (const ControllerSettings& c : cells) {
    const LinearDelaySystem system = LinearisedClosedLoop(model, c);
    const CharacteristicRoot r = RightmostRoot(system), f = RightmostRoot(system, fine);
    ASSERT_TRUE(r.refined && f.refined);
    EXPECT_LT(std::abs(r.root - f.root), 1e-9 * (1 + std::abs(f.root))) << c.G_C_star << " " << c.t_V_star;
    const Eigen::MatrixXcd delta = CharacteristicMatrix(system, r.root);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(delta).singularValues();
    EXPECT_LT(sv[sv.size() - 1], 1e-10 * sv[0]);
  }
}

}  // namespace
}  // namespace hoverlab
