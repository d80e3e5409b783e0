// Time per simulated wingbeat of the reduced model in its periodic quasi-steady mode (blade
// elements at every RK4 stage, 200 steps per wingbeat, 40 strips per wing).
// Run: build/tests/bench/periodic_bench
#include <benchmark/benchmark.h>

#include "sim/flight/flight_run.h"
#include "sim/flight/scenario.h"

namespace hoverlab {
namespace {

void BM_PeriodicQuasiSteadyWingbeat(benchmark::State& state) {
  Scenario scenario = LoadScenario(std::string(HOVERLAB_DATA_DIR) + "/scenarios/case1.json");
  scenario.aerodynamics = "quasi-steady";
  scenario.steps_per_wingbeat = 200;
  scenario.duration_wingbeats = 1;
  const ReducedModel model = LoadScenarioModel(scenario);
  for (auto _ : state) {
    FlightRun run = RunFlight(model, scenario.controller, scenario.PerturbationInSi(model.period_s), scenario.RunOptions());
    benchmark::DoNotOptimize(run.samples.data());
  }
  state.counters["wingbeats_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PeriodicQuasiSteadyWingbeat)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hoverlab

BENCHMARK_MAIN();
