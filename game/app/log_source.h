#pragma once
// The rows of a log in any of its formats (.csv, .csv.zst, .h5, .delta.h5),
// as the CSV text the run would have written with --log PATH.csv: the
// readers of logs (log_reader.h) parse that one text, so every format reads
// the same.

#include <string>

namespace hb::game::app {

// the log's CSV text, header first, a failed run's "# run ended" line last;
// chosen by extension (log_format.h; any other reads as CSV). Throws
// InputError naming the file: unreadable, a truncated or corrupt .zst, an
// .h5 that is no HDF5 file or not a log
std::string read_log_text(const std::string& path);

}  // namespace hb::game::app
