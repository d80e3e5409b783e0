// hoverlab: from synchronized high-speed footage of a hovering moth to 3D tracks, kinematics,
// fitted controllers and simulations. This file only dispatches; each subcommand lives in its
// own file and the numerics live in the libraries.
#include <CLI/CLI.hpp>
#include <glog/logging.h>
#include <cstdio>
#include <exception>
#include <vector>

#include "app/commands.h"
#include "core/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"hoverlab — multi-camera reconstruction, flight kinematics and simulation of hovering moths"};
  app.set_version_flag("--version", std::string("hoverlab ") + HOVERLAB_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, hoverlab::app::Runner>> commands;
  auto add = [&](const char* name, const char* description, auto add_command) {
    CLI::App* sub = app.add_subcommand(name, description);
    commands.emplace_back(sub, add_command(*sub));
  };
  add("calibrate", "DLT coefficients of each camera from a calibration object (DLTcal)",
      hoverlab::app::AddCalibrateCommand);
  add("reconstruct", "3D points and DLT residuals from digitized 2D points (DLTdv)",
      hoverlab::app::AddReconstructCommand);
  add("camera", "each camera's centre, orientation, principal point and distance from its DLT coefficients",
      hoverlab::app::AddCameraCommand);
  add("trim", "adjust the moth model's named kinematic parameters to hover (quasi-steady aerodynamics)",
      hoverlab::app::AddTrimCommand);
  add("derivatives", "stability derivatives by central differences of cycle-averaged forces (the study's procedure)",
      hoverlab::app::AddDerivativesCommand);
  add("mesh", "surface meshes of the moth (OBJ) with their mass properties against the model's",
      hoverlab::app::AddMeshCommand);
  add("figure", "figures on their own (wingbeat: forces along the wingtip path, Fig. 6a)",
      hoverlab::app::AddFigureCommand);
  add("cfd", "incompressible Navier-Stokes on a stretched Cartesian grid with immersed bodies (a case file)",
      hoverlab::app::AddCfdCommand);
  add("kinematics", "body pitch, half-strokes and stroke-plane angle from 3D tracks (xyzpts)",
      hoverlab::app::AddKinematicsCommand);
  add("simulate", "one run of the reduced flight model from a scenario: time series, summary, Figs. 10-12",
      hoverlab::app::AddSimulateCommand);
  add("track", "follow the four points through a trial's videos from a few seeded frames (xypts out)",
      hoverlab::app::AddTrackCommand);
  add("synth", "a synthetic six-camera trial with known truth from a reduced-model simulation",
      hoverlab::app::AddSynthCommand);
  add("fit", "controller gains, latencies and the perturbation estimated from a trial's kinematics (Ceres)",
      hoverlab::app::AddFitCommand);
  add("sweep", "stability map over controller gains or latencies (Figs. 9, 13), checked against characteristic roots",
      hoverlab::app::AddSweepCommand);

  // Ceres logs through glog; a command reports its own outcome (a fit's rank-deficient covariance
  // is a warning in fit.json, not a line of glog on stderr).
  google::InitGoogleLogging(argv[0]);
  FLAGS_minloglevel = google::GLOG_FATAL;
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // a malformed command line is bad input too
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const hoverlab::InputError& e) {
    std::fprintf(stderr, "hoverlab: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hoverlab: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
