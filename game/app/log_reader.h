#pragma once
// Reads a log written by --log back into frame states, by the column names of
// the log's own list (game/app/log_csv.h), so writer and reader cannot drift.

#include <string>
#include <vector>

#include "game/frame_state.h"

namespace hb::game::app {

// reads a log written by --log back into frame states, one per row;
// throws InputError naming the file, the line and the column
std::vector<FrameState> read_frame_states(const std::string& log_path);

}  // namespace hb::game::app
