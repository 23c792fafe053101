#pragma once
// The 1 kHz CSV log: a header naming every column, one row per tick, numbers
// printed with std::to_chars so that they read back to the same double.
// Columns, units and signs: docs/log-format.md.

#include <array>
#include <span>
#include <string>

#include "game/app/atomic_file.h"
#include "game/app/log_writer.h"
#include "game/frame_state.h"
#include "game/servo.h"

namespace hb::game::app {

// one column of the log: the one list the writer prints and the reader
// (read_frame_states) reads back by name, so the two cannot drift
struct LogColumn {
  const char* name;
  // as docs/log-format.md gives it; "" for a count or index
  const char* unit;
  double (*value)(const Sample&);
  // a column that may be empty: whether it has a value at this tick; an
  // empty field reads back as `empty_value`
  bool (*present)(const Sample&) = nullptr;
  double empty_value = 0.0;
  // the frame state's field the column fills when read back; null: none
  void (*to_frame)(FrameState&, double) = nullptr;
  // a whole-number column's range: a value outside (or with a fraction)
  // would not fit the frame's integer and is no log this program wrote
  bool whole = false;
  double min = 0.0;
  double max = 0.0;
};

// every column, in order
std::span<const LogColumn> log_columns() noexcept;

// the column names, in order
std::string log_header();

// one row, without the newline, into `buffer`; returns the characters written
std::size_t format_log_row(const Sample& s, char* buffer, std::size_t size) noexcept;

class CsvLog final : public LogWriter {
 public:
  explicit CsvLog(std::string path);
  // formats into a preallocated buffer and hands it to a buffered FILE
  void write(const Sample& s) noexcept override;
  // the last line of the log of a run that did not end as asked (max time,
  // failure, interrupt): "# run ended: REASON at t = T s" (docs/log-format.md)
  void mark_end(const char* reason, double t_s) override;
  void commit() override { file_.commit(); }

 private:
  AtomicFile file_;
  std::array<char, 2048> row_{};
};

}  // namespace hb::game::app
