#include "sim/flight/trim.h"

#include <gtest/gtest.h>

namespace hoverlab {
namespace {

TEST(TrimTest, TrimmedMothHovers) {
  const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca.json");
  TrimOptions options;
  TrimSummary summary;
  const MothModel trimmed = Trim(model, options, &summary);
  ASSERT_TRUE(summary.converged) << summary.report;
  const Eigen::Vector3d q = TrimQuantities(trimmed, options);
  const double weight = model.total_mass_kg * model.gravity_m_s2;
  EXPECT_NEAR(q.y() / weight, 1.0, 0.01);  // the issue: the weight within 1 %
  EXPECT_NEAR(q.x() / weight, 0.0, 1e-6);  // zero horizontal force (the trim tolerance)
  EXPECT_NEAR(q.z() / (weight * model.wing.length_m), 0.0, 1e-6);
  // Only the named parameters moved.
  EXPECT_EQ(trimmed.kinematics.feathering.sin, model.kinematics.feathering.sin);
  EXPECT_NE(trimmed.kinematics.positional.cos[0], model.kinematics.positional.cos[0]);
  // The untrimmed moth does not hover, so the test could fail.
  EXPECT_GT(std::abs(TrimQuantities(model, options).y() / weight - 1), 0.1);
}

}  // namespace
}  // namespace hoverlab
