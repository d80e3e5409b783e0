// hoverlab synth: a synthetic multi-camera trial with known truth, from a reduced-model
// simulation of a scenario (known controller, perturbation), filmed by the six-camera rig.
#include <algorithm>
#include <cstdio>

#include "app/commands.h"
#include "app/flight_poses.h"
#include "app/progress_bar.h"
#include "core/input_error.h"
#include "sim/flight/scenario.h"
#include "sim/render/synthetic_trial.h"

namespace hoverlab::app {
namespace {

struct SynthArgs {
  std::string scenario_path, out_dir;
  SyntheticTrialOptions options;
  int size_px = 256;
};

int RunSynth(SynthArgs args) {
  const Scenario scenario = LoadScenario(args.scenario_path);
  AeroDerivatives derivatives;
  const ReducedModel reduced = LoadScenarioModel(scenario, &derivatives);
  const MothModel moth = LoadMothModel(scenario.model_path);
  args.options.rig.width_px = args.options.rig.height_px = args.size_px;
  args.options.Check();
  FlightRunOptions run_options = scenario.RunOptions();
  const double duration_s = (args.options.frames + 1) / args.options.frame_rate_hz;
  run_options.duration_wingbeats = std::max(run_options.duration_wingbeats, duration_s / reduced.period_s + 1);
  run_options.record = true;
  const FlightRun run = RunFlight(reduced, scenario.controller, scenario.PerturbationInSi(reduced.period_s), run_options);
  if (run.samples.size() < 2) throw InputError::In(args.scenario_path, "the simulation produced no time series");
  if (run.diverged && run.diverged_at_s < duration_s) {
    std::fprintf(stderr, "hoverlab: warning: the simulation diverged at %.3f s, inside the trial; the moth is held there\n",
                 run.diverged_at_s);
  }
  SyntheticTrialTruth truth;
  truth.pose = [&run](double t) { return PoseAt(run.samples, t); };
  truth.description = {{"scenario", ScenarioToJson(scenario)},
                       {"controller", {{"G_C_star", scenario.controller.G_C_star},
                                       {"G_V_star", scenario.controller.G_V_star},
                                       {"t_C_star", scenario.controller.t_C_star},
                                       {"t_V_star", scenario.controller.t_V_star}}},
                       {"simulation", {{"diverged", run.diverged}, {"peak_tilt_deg", run.peak_tilt_rad * 180 / 3.141592653589793}}}};
  args.options.name = scenario.name;
  ProgressBar bar("synth " + std::to_string(args.options.frames) + " frames x 6 cameras");
  WriteSyntheticTrial(moth, truth, args.options, args.out_dir, [&bar](int done, int total) { bar.Update(done, total); });
  std::printf("wrote %s: %d frames at %g fps, 6 cameras %dx%d, in %.1f s\n", args.out_dir.c_str(), args.options.frames,
              args.options.frame_rate_hz, args.size_px, args.size_px, bar.elapsed_s());
  return 0;
}

}  // namespace

Runner AddSynthCommand(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  app.add_option("--scenario", args->scenario_path, "reduced-model scenario (data/scenarios/*.json)")->required();
  app.add_option("--out", args->out_dir, "trial folder to create (must not exist)")->required();
  app.add_option("--frames", args->options.frames, "frames per camera")->capture_default_str();
  app.add_option("--fps", args->options.frame_rate_hz, "frame rate")->capture_default_str();
  app.add_option("--size", args->size_px, "frame width and height in pixels")->capture_default_str();
  app.add_option("--seed", args->options.seed, "seed of every noise")->capture_default_str();
  app.add_option("--noise", args->options.sensor_noise_grey, "sensor noise, grey levels")->capture_default_str();
  app.add_option("--digitizing-noise", args->options.digitizing_noise_px, "noise of the digitized points, px")
      ->capture_default_str();
  app.add_option("--blur", args->options.blur_subframes, "renders averaged per frame (motion blur); 1 = none")
      ->capture_default_str();
  app.add_option("--trails", args->options.trail_frames, "draw wingtip trails over this many past frames (0: none)")
      ->capture_default_str();
  app.add_flag("--matlab-digits", args->options.matlab_digits, "write DLT coefficients with 5 significant digits");
  return [args] { return RunSynth(*args); };
}

}  // namespace hoverlab::app
