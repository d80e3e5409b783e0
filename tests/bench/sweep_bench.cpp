// One full stability map of the reduced model: 100 × 100 neurosensory controllers, 20 wingbeats each
// at 50 steps per wingbeat, with the linearised aerodynamics of the default moth (the goal:
// at most 2 s per map on the 2-core machine), and separately the characteristic roots of the
// same cells. Run: build/tests/bench/sweep_bench
#include <benchmark/benchmark.h>

#include <numbers>

#include "sim/flight/aero_derivatives.h"
#include "sim/flight/sweep.h"
#include "sim/model/mass_properties.h"

namespace hoverlab {
namespace {

ReducedModel DefaultModel() {
  const MothModel moth = LoadMothModel(HOVERLAB_DATA_DIR "/moth/manduca_trimmed.json");
  return MakeReducedModel(moth, ComputeMassProperties(moth),
                          ReadAeroDerivatives(HOVERLAB_DATA_DIR "/moth/derivatives_quasi_steady.json"));
}

void Map(benchmark::State& state, SweepVariables vary, bool roots) {
  const ReducedModel model = DefaultModel();
  Perturbation<double> tilt;  // data/scenarios/case1.json
  tilt.initial_tilt_rad = 10 * std::numbers::pi / 180;
  SweepOptions options = StudySweep(vary, 100);
  options.roots = roots;
  int unstable = 0;
  for (auto _ : state) {
    const SweepMap map =
        RunSweep(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0}, tilt, FlightRunOptions{}, options);
    unstable = 0;
    for (const SweepCell& cell : map.cells) unstable += cell.diverged;
    benchmark::DoNotOptimize(map.cells.data());
  }
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e4, benchmark::Counter::kIsRate);
  state.counters["diverged_cells"] = unstable;
}

void BM_GainMap(benchmark::State& state) { Map(state, SweepVariables::kGains, false); }
void BM_LatencyMap(benchmark::State& state) { Map(state, SweepVariables::kLatencies, false); }
void BM_GainMapWithRoots(benchmark::State& state) { Map(state, SweepVariables::kGains, true); }
void BM_LatencyMapWithRoots(benchmark::State& state) { Map(state, SweepVariables::kLatencies, true); }

BENCHMARK(BM_GainMap)->Unit(benchmark::kSecond)->UseRealTime()->MinTime(3);
BENCHMARK(BM_LatencyMap)->Unit(benchmark::kSecond)->UseRealTime()->MinTime(3);
BENCHMARK(BM_GainMapWithRoots)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_LatencyMapWithRoots)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace hoverlab

BENCHMARK_MAIN();
