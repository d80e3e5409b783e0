// Reconstruction throughput in point-frames per second: one 3D point from all its cameras, with
// its DLTdv8 residual. The goal is at least 5 million per second for 6 cameras on the
// 2-core machine. Run: build/tests/bench/reconstruct_bench
#include <benchmark/benchmark.h>

#include "calib/reconstruction.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

PointTracks2d MakeTrial(const testing::SyntheticRig& rig, int frames, int points) {
  std::mt19937 rng(1);
  PointTracks2d tracks;
  for (int p = 0; p < points; ++p) tracks.point_names.push_back("pt" + std::to_string(p + 1));
  tracks.num_cameras = static_cast<int>(rig.cameras.size());
  tracks.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int p = 0; p < points; ++p) {
      const Eigen::Vector3d x = testing::RandomPoints(1, 0.08, rng)[0];
      for (int c = 0; c < tracks.num_cameras; ++c)
        tracks.at(f, p, c) = testing::AddNoise(rig.cameras[c].Project(x), 0.5, rng);
    }
  return tracks;
}

void BM_Reconstruct(benchmark::State& state) {
  const int cameras = static_cast<int>(state.range(0));
  const bool refine = state.range(1) != 0;
  const auto rig = testing::MakeRig(cameras, 1);
  const PointTracks2d tracks = MakeTrial(rig, 25000, 4);  // a 25 s trial at 1000 fps, 4 points
  ReconstructionOptions options;
  options.triangulation.refine = refine;
  for (auto _ : state) {
    PointTracks3d xyz = Reconstruct(rig.cameras, tracks, options);
    benchmark::DoNotOptimize(xyz.x_in_lab.data());
  }
  state.counters["point_frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 25000.0 * 4.0, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Reconstruct)->Args({6, 0})->Args({2, 0})->Args({6, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hoverlab

BENCHMARK_MAIN();
