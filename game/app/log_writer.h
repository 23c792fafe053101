#pragma once
// The 1 kHz log's writer, whatever its format: CSV (log_csv.h), the same CSV
// zstd-compressed (log_zst.h) or HDF5 (log_h5.h: .h5, .delta.h5), chosen by
// the path's extension. The runners see only this interface.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "game/sample.h"

namespace hb::game::app {

class LogWriter {
 public:
  virtual ~LogWriter() = default;
  // one row per tick: allocates nothing and throws nothing
  virtual void write(const Sample& s) noexcept = 0;
  // a run that did not end as asked (max time, failure, interrupt) says so
  // last (docs/log-format.md)
  virtual void mark_end(const char* reason, double t_s) = 0;
  // written whole and renamed into place; until then the file has a
  // temporary name, removed when the writer goes away uncommitted
  virtual void commit() = 0;
};

// the writer for `path` by its extension (.csv, .csv.zst, .h5, .delta.h5;
// others throw InputError naming the path and --log); `run_record` is the
// run's first event (run_command.cpp), kept as the file's attributes by the
// .h5 writer
std::unique_ptr<LogWriter> open_log(const std::string& path, const nlohmann::json& run_record);

}  // namespace hb::game::app
