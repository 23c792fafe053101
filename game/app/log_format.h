#pragma once
// The formats of the 1 kHz log, told by the path's extension: .csv (text),
// .csv.zst (the same text, zstd-compressed), .h5 (HDF5, a dataset per
// column) and .delta.h5 (the same with hapticboard's delta filter, smaller;
// other readers need its plugin). docs/log-format.md.

#include <string>

namespace hb::game::app {

enum class LogFormat { kCsv, kCsvZst, kH5, kH5Delta, kUnknown };

// by the path's extension, case-insensitive; kUnknown for any other
LogFormat log_format_of(const std::string& path);

// the format a --log may be written in; throws InputError naming the path
// and `option` for any other extension
LogFormat checked_log_format(const std::string& path, const char* option);

// the last line of a run that did not end as asked (docs/log-format.md):
// "# run ended: REASON at t = T s\n"
std::string end_mark_line(const char* reason, double t_s);

}  // namespace hb::game::app
