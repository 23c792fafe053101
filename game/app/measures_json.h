#pragma once
// A trial's record and measures as the JSON object the summary keeps per
// trial and `hapticboard measure` prints (names: docs/summary.md,
// docs/measures.md), and the same flattened into CSV columns.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "game/app/batch_runner.h"

namespace hb::game::app {

// the summary's object of one trial: its record and every measure
nlohmann::json trial_json(const TrialRecord& t);

// the measures beyond the record's own keys, added into `trial`
void add_measures_json(const TrialMeasures& m, nlohmann::json& trial);

// one trial object as CSV columns: nested keys joined by '.', lists of
// numbers joined by ' ', lists of objects left out; numbers as in the JSON
std::vector<std::pair<std::string, std::string>> csv_fields(const nlohmann::json& trial);

}  // namespace hb::game::app
