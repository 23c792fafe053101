#pragma once
// The events of a run as JSON Lines (`--events PATH.jsonl`): one object per
// line, in time order, each with t (s) and type. Fields: docs/events.md.

#include <string>

#include <nlohmann/json.hpp>

#include "game/app/atomic_file.h"
#include "game/rules.h"

namespace hb::game::app {

// one event as the JSON object written to the file
nlohmann::json event_json(const Event& e);

class EventLog {
 public:
  explicit EventLog(std::string path) : file_(std::move(path)) {}
  void write(const Event& e);
  void write(const nlohmann::json& object);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
};

}  // namespace hb::game::app
