#pragma once
// The 1 kHz CSV log: a header naming every column, one row per tick, numbers
// printed with std::to_chars so that they read back to the same double.
// Columns, units and signs: docs/log-format.md.

#include <array>
#include <string>

#include "game/atomic_file.h"
#include "game/servo.h"

namespace hb::game {

// the column names, in order
std::string log_header();

// one row, without the newline, into `buffer`; returns the characters written
std::size_t format_log_row(const Sample& s, char* buffer, std::size_t size) noexcept;

class CsvLog {
 public:
  explicit CsvLog(std::string path);
  // formats into a preallocated buffer and hands it to a buffered FILE
  void write(const Sample& s) noexcept;
  // the last line of the log of a run that did not end as asked (max time,
  // failure, interrupt): "# run ended: REASON at t = T s" (docs/log-format.md)
  void mark_end(const char* reason, double t_s);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  std::array<char, 2048> row_{};
};

}  // namespace hb::game
