#pragma once
// What `render` reads of a recorded run's events (`--events`): the run
// record of its first line, the trials and the messages, each field
// checked for its type and the times for their order (docs/events.md).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hb::game::app {

struct RecordedRun {
  std::string path;
  bool has_run_record = false;
  std::string game;
  std::string level_file;
  std::string level_hash;  // empty in files written before it was recorded
  std::string config_file;
  std::string config_hash;
  std::string condition;
  std::uint64_t seed = 1;
  int first_order = 0;            // the target order of the first trial (an experiment's block)
  std::vector<int> trial_starts;  // the trial numbers of the trial_start events, in order
  std::vector<std::pair<double, std::string>> messages;
  double last_t_s = 0.0;
};

// throws InputError naming the file, line and field
RecordedRun read_recorded_events(const std::string& path);

// the FNV-1a 64 of a file's bytes, 16 hex digits: the identity of a level
// or config recorded with a run; throws InputError when it cannot be read
std::string file_hash(const std::string& path);

}  // namespace hb::game::app
