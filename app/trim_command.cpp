// hoverlab trim: the quasi-steady moth adjusted to hover.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/commands.h"
#include "core/atomic_output.h"
#include "core/input_error.h"
#include "sim/flight/trim.h"
#include "sim/model/mass_properties.h"

namespace hoverlab::app {
namespace {

struct TrimArgs {
  std::string model_path, out_path;
};

int RunTrim(const TrimArgs& args) {
  const MothModel model = LoadMothModel(args.model_path);
  const MassProperties mp = ComputeMassProperties(model);
  std::printf("%s: m = %.4g kg (body %.4g, wings %.4g), I_b = %.3g kg m^2, I_w = %.3g kg m^2 (wings %.1f %% of the\n"
              "  pitch inertia about the centre of mass), d_b = (%.2f, %.2f) mm, wing area %.3g cm^2, r2/R = %.3f\n",
              args.model_path.c_str(), model.total_mass_kg, mp.body_mass_kg, mp.wing_pair_mass_kg,
              mp.body_pitch_inertia_kg_m2, mp.wing_pair_pitch_inertia_kg_m2, 100 * mp.wing_share_of_pitch_inertia,
              1e3 * mp.body_com_in_body_m.x(), 1e3 * mp.body_com_in_body_m.y(), 1e4 * mp.wing_area_m2, mp.r2_over_R);
  TrimOptions options;
  TrimSummary summary;
  const MothModel trimmed = Trim(model, options, &summary);
  const double deg = 180 / std::numbers::pi;
  std::printf("trim: %s after %d iterations\n", summary.report.c_str(), summary.iterations);
  for (std::size_t i = 0; i < model.trim_parameters.size(); ++i) {
    std::printf("  %-18s %9.4f deg -> %9.4f deg\n", model.trim_parameters[i].c_str(), summary.initial_parameters[i] * deg,
                summary.final_parameters[i] * deg);
  }
  std::printf("  cycle-mean lab force (%.3e, %.6e) N against weight %.6e N; moment about the centre of mass %.2e N m\n",
              summary.mean_force_lab_N.x(), summary.mean_force_lab_N.y(), summary.weight_N, summary.mean_moment_cm_Nm);
  if (!summary.converged) {
    std::fprintf(stderr, "hoverlab: trim did not converge (%s); no model written\n", summary.report.c_str());
    return 3;
  }
  WriteFileAtomically(args.out_path, MothModelToJson(trimmed));
  std::printf("wrote %s\n", args.out_path.c_str());
  return 0;
}

}  // namespace

Runner AddTrimCommand(CLI::App& app) {
  auto args = std::make_shared<TrimArgs>();
  app.add_option("--model", args->model_path, "moth model (data/moth/manduca.json)")->required();
  app.add_option("--out", args->out_path, "trimmed model to write")->required();
  return [args] { return RunTrim(*args); };
}

}  // namespace hoverlab::app
