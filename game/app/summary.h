#pragma once
// The summary of a run (`--summary PATH.json`): what was played and, per
// trial, its measures. Fields: docs/summary.md.

#include <string>

#include <nlohmann/json.hpp>

#include "game/app/atomic_file.h"
#include "game/app/batch_runner.h"
#include "game/app/run_setup.h"

namespace hb::game::app {

nlohmann::json summary_json(const RunChoices& choices, const RunSetup& setup,
                            const RunStats& stats);

// writes the summary into `file` (opened before the run) and commits it
void write_summary(AtomicFile& file, const nlohmann::json& summary);

}  // namespace hb::game::app
