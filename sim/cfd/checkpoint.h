// Checkpoints: the whole FlowState, bit for bit (raw doubles, ghosts included), so a run restarted
// from one continues exactly as the uninterrupted run would have. A short text line names the
// format; the grid size and dt are stored and checked on reading.
#pragma once

#include <string>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

std::string CheckpointBytes(const Grid& grid, double dt_s, const FlowState& state);
// Written through a temporary and renamed (a crash never leaves half a checkpoint).
void WriteCheckpoint(const std::string& path, const Grid& grid, double dt_s, const FlowState& state);
// Throws InputError when PATH is not a checkpoint of this grid and dt.
FlowState ReadCheckpoint(const std::string& path, const Grid& grid, double dt_s);

}  // namespace hoverlab::cfd
