#pragma once
// The log as HDF5 (--log PATH.h5): one chunked, extendible float64 dataset
// per column of the log's one list (log_csv.h log_columns), named as the
// CSV's header names it, shuffled and deflated, its unit as the attribute
// "unit"; the run's record (the events' first line) as attributes of the
// file, and a failed run's end as "run_ended" and "run_ended_t_s".
// Rows are gathered in a preallocated chunk and written a chunk at a time.
// docs/log-format.md.

#include <memory>
#include <string>

#include "game/app/log_writer.h"

namespace hb::game::app {

// throws InputError naming `path` when it cannot be created
std::unique_ptr<LogWriter> open_h5_log(const std::string& path, const nlohmann::json& run_record);

}  // namespace hb::game::app
