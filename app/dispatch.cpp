#include "app/dispatch.h"

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "core/input_error.h"

namespace hoverlab::app {

std::vector<std::pair<CLI::App*, Runner>> RegisterCommands(CLI::App& app) {
  std::vector<std::pair<CLI::App*, Runner>> commands;
  auto add = [&](const char* name, const char* description, auto add_command) {
    CLI::App* sub = app.add_subcommand(name, description);
    commands.emplace_back(sub, add_command(*sub));
  };
  add("calibrate", "DLT coefficients of each camera from a calibration object (DLTcal)",
      AddCalibrateCommand);
  add("reconstruct", "3D points and DLT residuals from digitized 2D points (DLTdv)",
      AddReconstructCommand);
  add("camera", "each camera's centre, orientation, principal point and distance from its DLT coefficients",
      AddCameraCommand);
  add("trim", "adjust the moth model to hover (quasi-steady: its named kinematic parameters; cfd: two of them and the weight)",
      AddTrimCommand);
  add("derivatives", "stability derivatives by central differences of cycle-averaged forces (the study's procedure)",
      AddDerivativesCommand);
  add("mesh", "surface meshes of the moth (OBJ) with their mass properties against the model's",
      AddMeshCommand);
  add("figure", "figures on their own (wingbeat, Fig. 6a; comparison, parameters, side-by-side of a replay)",
      AddFigureCommand);
  add("cfd", "incompressible Navier-Stokes on a stretched Cartesian grid with immersed bodies (a case file)",
      AddCfdCommand);
  add("kinematics", "body pitch, half-strokes and stroke-plane angle from 3D tracks (xyzpts)",
      AddKinematicsCommand);
  add("simulate", "one run of the reduced flight model from a scenario: time series, summary, Figs. 10-12",
      AddSimulateCommand);
  add("track", "follow the four points through a trial's videos from a few seeded frames (xypts out)",
      AddTrackCommand);
  add("synth", "a synthetic six-camera trial with known truth from a reduced-model simulation",
      AddSynthCommand);
  add("fit", "controller gains, latencies and the perturbation estimated from a trial's kinematics (Ceres)",
      AddFitCommand);
  add("replay", "a trial end to end: reconstruct, kinematics, fit, simulate, experiment beside simulation, report",
      AddReplayCommand);
  add("sweep", "stability map over controller gains or latencies (Figs. 9, 13), checked against characteristic roots",
      AddSweepCommand);
  return commands;
}

int RunStage(const std::vector<std::string>& args) {
  CLI::App app{"hoverlab"};
  app.require_subcommand(1);
  const auto commands = RegisterCommands(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  app.parse(reversed);
  for (const auto& [sub, run] : commands) {
    if (sub->parsed()) return run();
  }
  throw InputError("no subcommand in: " + (args.empty() ? std::string() : args.front()));
}

}  // namespace hoverlab::app
