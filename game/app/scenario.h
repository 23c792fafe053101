#pragma once
// Scripted game-logic tests: a scenario file names a level, a stylus script,
// a duration and the events and states expected (docs/scenarios.md).
// `hapticboard scenario FILE...` plays each and reports every expectation
// that failed, with what happened instead.

#include <cstdio>
#include <string>
#include <vector>

namespace hb::game::app {

// Plays every file; PASS and FAIL lines and the totals go to `out`. A file
// with an expectation that cannot be checked (or any other bad input) is
// not played: its one error line goes to `err` and the others still run.
// Returns 0 when every file passed, 1 when one failed, 2 when one was bad
// input (docs/scenarios.md "Results").
int run_scenarios(const std::vector<std::string>& files, std::FILE* out = stdout,
                  std::FILE* err = stderr);

}  // namespace hb::game::app
