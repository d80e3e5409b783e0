// The fit's 95 % intervals mean what they say: over ten synthetic trials of the study's Case 1
// (20 wingbeats at 1000 fps, 0.5° noise on every sample, gaps), each true parameter lies inside its
// interval in at least 9 of the 10 (the criterion; with honest intervals the count of
// misses is Binomial(10, 0.05), P(≥ 2 misses) = 8.6 % per parameter — so the seeds are fixed).
#include <gtest/gtest.h>

#include "fitting/controller_fit.h"
#include "tests/fitting/synthetic_pitch.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

TEST(ControllerFitCoverage, TrueValuesInsideTheirIntervalsInNineOfTenSeeds) {
  const ReducedModel model = testing::DefaultReducedModel();
  const FitVector truth = testing::CaseOneTruth();
  const ControllerFitOptions options = testing::TiltFitOptions();
  const std::vector<int> checked{kRateGainStar, kAngleGainStar, kRateLatencyStar, kAngleLatencyStar, kInitialTiltDeg};
  const FitVector start = testing::OffStart();
  std::vector<int> inside(kFitParameterCount, 0);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const MeasuredPitch measured = testing::SyntheticPitch(model, truth, 20, 0.5, 100 + seed);
    const ControllerFit fit = FitController(model, measured, start, options);
    ASSERT_TRUE(fit.covariance_ok) << "seed " << seed;
    EXPECT_TRUE(fit.identifiable) << "seed " << seed;
    for (int k : checked) {
      const bool in = fit.ci95_low[k] <= truth[k] && truth[k] <= fit.ci95_high[k];
      inside[k] += in ? 1 : 0;
      std::printf("seed %2u %-18s %.5f [%.5f, %.5f]%s\n", seed, FitParameters()[k].key, fit.estimate[k],
                  fit.ci95_low[k], fit.ci95_high[k], in ? "" : "  MISS");
    }
  }
  for (int k : checked) EXPECT_GE(inside[k], 9) << FitParameters()[k].key;
}

}  // namespace
}  // namespace hoverlab
