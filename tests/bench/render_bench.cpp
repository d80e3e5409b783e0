// Frames rendered per second at 512 × 512 through a DLT camera (OSMesa, software rasteriser),
// the moth at a new wingbeat phase each frame (scene building included, as in synthetic footage).
// Run: build/tests/bench/render_bench
#include <benchmark/benchmark.h>

#include "calib/pinhole.h"
#include "sim/render/osmesa_renderer.h"
#include "tests/support/synthetic_rig.h"

namespace hoverlab {
namespace {

void BM_RenderMoth512(benchmark::State& state) {
  const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  const MothMeshes meshes = MakeMothMeshes(model);
  auto rig = testing::MakeRig(1, 1);
  rig.pinholes[0].principal_distance_px *= 1.5;  // 512 px frame, moth ≈ 1/4 of it
  rig.pinholes[0].principal_point_px = {256.5, 256.5};
  const DltCamera camera = DltFromPinhole(rig.pinholes[0]);
  OsmesaRenderer renderer(512, 512);
  const GlCamera gl = GlCameraFromDlt(camera, 512, 512, Eigen::Vector3d::Zero());
  int frame = 0;
  for (auto _ : state) {
    const Scene scene = BuildMothScene(model, meshes, MothPose{Eigen::Vector3d::Zero(), 0.6, 0.35, frame++ * 1e-3});
    GreyImage image = renderer.Render(scene, gl);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RenderMoth512)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hoverlab

BENCHMARK_MAIN();
