#pragma once
// Reads a log written by --log back into whole samples (every field the log
// prints), row by row, by the column names of the log's own list
// (game/app/log_csv.h log_columns): what `hapticboard measure` feeds the
// measures. read_frame_states (log_reader.h) reads only a frame's columns.

#include <functional>
#include <string>
#include <string_view>

#include "game/sample.h"

namespace hb::game::app {

// calls `each` with every row's sample and its line; throws InputError
// naming the file, the line and the column
void read_samples(const std::string& log_path,
                  const std::function<void(const Sample&, int line)>& each);

// the log columns read_samples fills; every column of log_columns() is one
bool sample_reader_knows(std::string_view column) noexcept;

}  // namespace hb::game::app
