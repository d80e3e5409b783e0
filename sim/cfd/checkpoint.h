// Checkpoints: the whole FlowState, bit for bit (raw doubles, ghosts included), so a run restarted
// from one continues exactly as the uninterrupted run would have. A short text line names the
// format; the grid size and dt are stored and checked on reading. Format 2 adds the record of the
// moving bodies' motion (MothFlow::MotionRecord: the flight state, its delay history and the
// loads its placement came from), empty for a case without moving bodies; format 1 files (no
// record) are still read.
#pragma once

#include <string>
#include <vector>

#include "sim/cfd/flow_state.h"
#include "sim/cfd/grid.h"

namespace hoverlab::cfd {

struct Checkpoint {
  FlowState state;
  std::vector<double> motion;  // empty: no moving bodies
};

std::string CheckpointBytes(const Grid& grid, double dt_s, const FlowState& state,
                            const std::vector<double>& motion = {});
// Written through a temporary and renamed (a crash never leaves half a checkpoint).
void WriteCheckpoint(const std::string& path, const Grid& grid, double dt_s, const FlowState& state,
                     const std::vector<double>& motion = {});
// Throws InputError when PATH is not a checkpoint of this grid and dt.
Checkpoint ReadCheckpointWithMotion(const std::string& path, const Grid& grid, double dt_s);
// The same for a case without moving bodies: also throws when the checkpoint has a motion record.
FlowState ReadCheckpoint(const std::string& path, const Grid& grid, double dt_s);

}  // namespace hoverlab::cfd
