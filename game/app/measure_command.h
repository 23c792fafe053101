#pragma once
// `hapticboard measure LOG.csv [--events E.jsonl] [--format csv|json]`: the
// measures of every trial of a recorded run (docs/measures.md), computed by
// the same accumulator as the run's summary, from the log's samples and the
// events' trial ends and role exchanges; one CSV row or JSON object a trial.

#include <string>

namespace CLI {
class App;
}

namespace hb::game::app {

struct MeasureChoices {
  std::string log_path;
  // default: events.jsonl beside the log (README's out/log.csv, out/events.jsonl)
  std::string events_path;
  std::string format = "csv";
};

CLI::App* add_measure_command(CLI::App& app, MeasureChoices& choices);

// throws InputError; returns the exit status
int measure_recorded_run(const MeasureChoices& choices);

}  // namespace hb::game::app
