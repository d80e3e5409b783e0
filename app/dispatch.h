// The subcommands on a CLI11 app (main.cpp registers them once), and one subcommand run in-process
// from an argument list, so that `hoverlab replay` runs the stages exactly as their commands do,
// with the same files, checks and messages.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.h"

namespace hoverlab::app {

std::vector<std::pair<CLI::App*, Runner>> RegisterCommands(CLI::App& app);

// Runs ARGS ({"kinematics", "--xyzpts", ...}) as `hoverlab ARGS...` would, returning its status;
// throws InputError for bad input and CLI::ParseError for a malformed list.
int RunStage(const std::vector<std::string>& args);

}  // namespace hoverlab::app
