#pragma once
// The trials of a block played in real time, one JSON object a line, each
// written and flushed to the disk (fsync) as its trial ends, so that a crash
// or a power cut keeps every trial a person finished; `--resume` reads them
// and plays the block on from its first unfinished trial
// (docs/experiments.md, "Resuming").

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hb::game::app {

class TrialJournal {
 public:
  // opens `path` for appending; throws InputError naming it
  explicit TrialJournal(std::string path);
  ~TrialJournal();
  TrialJournal(const TrialJournal&) = delete;
  TrialJournal& operator=(const TrialJournal&) = delete;

  // one line, on the disk when this returns; throws std::runtime_error
  void append(const nlohmann::json& line);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

// the journal's lines; a last line a crash cut off is left out; none when
// there is no file. Throws InputError on a whole line that is no JSON object
std::vector<nlohmann::json> read_journal(const std::string& path);

}  // namespace hb::game::app
