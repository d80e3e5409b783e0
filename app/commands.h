// The subcommands of the hoverlab executable. Each Add*Command registers its options on the app and
// returns the function that runs it once the command line is parsed. Runners throw InputError for
// bad input; main() turns that into one line on stderr and exit status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hoverlab::app {

using Runner = std::function<int()>;

Runner AddCalibrateCommand(CLI::App& app);
Runner AddReconstructCommand(CLI::App& app);
Runner AddCameraCommand(CLI::App& app);
Runner AddKinematicsCommand(CLI::App& app);
Runner AddTrimCommand(CLI::App& app);
Runner AddDerivativesCommand(CLI::App& app);
Runner AddFigureCommand(CLI::App& app);
Runner AddMeshCommand(CLI::App& app);
Runner AddCfdCommand(CLI::App& app);
Runner AddSimulateCommand(CLI::App& app);
Runner AddSweepCommand(CLI::App& app);
Runner AddSynthCommand(CLI::App& app);
Runner AddTrackCommand(CLI::App& app);
Runner AddFitCommand(CLI::App& app);
Runner AddReplayCommand(CLI::App& app);

}  // namespace hoverlab::app
