#include "sim/flight/controller.h"

#include <gtest/gtest.h>

#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

TEST(ControllerTest, NormalisationFollowsPaperEquations16And17) {
  const ReducedModel model = testing::DefaultReducedModel();
  const ControllerSettings settings{ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0};
  const NeurosensoryGains<double> g = GainsInSi(settings, model);
  const double mgL = model.total_mass_kg() * model.gravity_m_s2 * model.wing_length_m;
  EXPECT_DOUBLE_EQ(g.G_C, 0.2 * mgL * model.period_s);
  EXPECT_DOUBLE_EQ(g.G_V, 0.1 * mgL);
  EXPECT_DOUBLE_EQ(g.t_C_s, 0.1 * model.period_s);
  EXPECT_DOUBLE_EQ(g.t_V_s, model.period_s);
}

TEST(ControllerTest, Equation15OpposesRateAndAngleErrors) {
  const NeurosensoryGains<double> g{2.0, 3.0, 0.0, 0.0};
  // Nose-up rate and a nose-up stroke plane both call for a nose-down torque on the wings.
  EXPECT_DOUBLE_EQ(NeurosensoryTorque(g, 0.5, 0.3, 0.3), -1.0);
  EXPECT_DOUBLE_EQ(NeurosensoryTorque(g, 0.0, 0.5, 0.3), -0.6);
  EXPECT_DOUBLE_EQ(NeurosensoryTorque(g, -0.5, 0.1, 0.3), 1.0 + 0.6);
}

TEST(ControllerTest, EachControllerHasItsHingeMode) {
  EXPECT_EQ(HingeModeOf(ControllerType::kOpenLoop), HingeMode::kLocked);
  EXPECT_EQ(HingeModeOf(ControllerType::kIdealised), HingeMode::kStrokePlaneHeld);
  EXPECT_EQ(HingeModeOf(ControllerType::kNeurosensory), HingeMode::kFree);
  EXPECT_EQ(ControllerTypeName(ControllerType::kIdealised), "idealised");
}

}  // namespace
}  // namespace hoverlab
