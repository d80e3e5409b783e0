// hoverlab derivatives: the study's central-difference stability derivatives.
#include <cstdio>

#include "app/commands.h"
#include "core/atomic_output.h"
#include "core/input_error.h"
#include "sim/flight/derivatives.h"

namespace hoverlab::app {
namespace {

struct DerivativesArgs {
  std::string aero = "quasi-steady", model_path, out_path;
  DerivativeOptions options;
};

int RunDerivatives(const DerivativesArgs& args) {
  if (args.aero == "cfd") {
    throw InputError("--aero cfd: the coupled CFD is not part of this build yet; use --aero quasi-steady");
  }
  if (args.aero != "quasi-steady") throw InputError("--aero: expected quasi-steady or cfd, found '" + args.aero + "'");
  const MothModel model = LoadMothModel(args.model_path);
  const AeroDerivatives d = QuasiSteadyDerivatives(model, args.options);
  std::printf("%s, quasi-steady, about the hinge in the stroke-plane frame\n", args.model_path.c_str());
  std::printf("  trim  F_s = (%.4e, %.4e) N   M = %.4e N m\n", d.trim_force_N.x(), d.trim_force_N.y(), d.trim_moment_Nm);
  std::printf("  X_u %.4e  X_w %.4e  X_q %.4e\n", d.D_F(0, 0), d.D_F(0, 1), d.D_F(0, 2));
  std::printf("  Z_u %.4e  Z_w %.4e  Z_q %.4e\n", d.D_F(1, 0), d.D_F(1, 1), d.D_F(1, 2));
  std::printf("  M_u %.4e  M_w %.4e  M_q %.4e\n", d.D_M(0, 0), d.D_M(0, 1), d.D_M(0, 2));
  std::printf("  (N/(m/s), N/(rad/s), N m/(m/s), N m/(rad/s); deltas %.3g m/s, %.3g m/s, %.3g rad/s)\n", d.delta_u_m_s,
              d.delta_w_m_s, d.delta_q_rad_s);
  WriteFileAtomically(args.out_path, AeroDerivativesToJson(d));
  std::printf("wrote %s\n", args.out_path.c_str());
  return 0;
}

}  // namespace

Runner AddDerivativesCommand(CLI::App& app) {
  auto args = std::make_shared<DerivativesArgs>();
  app.add_option("--aero", args->aero, "aerodynamic model: quasi-steady (cfd comes with the CFD)")->capture_default_str();
  app.add_option("--model", args->model_path, "moth model, trimmed (hoverlab trim)")->required();
  app.add_option("--out", args->out_path, "derivatives file to write (D.json)")->required();
  app.add_option("--delta-u", args->options.delta_u_m_s, "velocity step du, m/s")->capture_default_str();
  app.add_option("--delta-w", args->options.delta_w_m_s, "velocity step dw, m/s")->capture_default_str();
  app.add_option("--delta-q", args->options.delta_q_rad_s, "pitch-rate step dq, rad/s")->capture_default_str();
  return [args] { return RunDerivatives(*args); };
}

}  // namespace hoverlab::app
