// hapticboard measure: the measures of a saved log agree with the run's
// summary to the last printed digit, for every condition of both games, and
// bad input is one line naming file, line and field, exit status 2.

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace hb::test {
namespace {

namespace fs = std::filesystem;

// one short recorded run: log, events and summary in `dir`
void record_run(const fs::path& dir, const std::string& game, const std::string& condition) {
  const Result r = run_hapticboard(
      "run --game " + game + " --condition " + condition +
      " --trials 1 --stylus simulated --seed 5 --log " + quoted(dir / "log.csv") + " --events " +
      quoted(dir / "events.jsonl") + " --summary " + quoted(dir / "summary.json"));
  ASSERT_EQ(r.status, 0) << r.err;
}

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

// every condition of both games: the measure command's objects are the
// summary's trial objects, key for key and digit for digit
class MeasureAgrees : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(MeasureAgrees, WithTheSummaryToTheLastDigit) {
  const auto [game, condition] = GetParam();
  const fs::path dir = fresh_dir(std::string("measure_") + game + "_" + condition);
  record_run(dir, game, condition);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  const Result json = run_hapticboard("measure " + quoted(dir / "log.csv") + " --format json");
  ASSERT_EQ(json.status, 0) << json.err;
  const std::vector<nlohmann::json> trials = json_lines(json.out);
  ASSERT_EQ(trials.size(), summary["trials"].size());
  ASSERT_FALSE(trials.empty());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(trials[i].dump(), summary["trials"][i].dump()) << "trial " << i + 1;
  }
  // the measures are there and not all zero
  const nlohmann::json& t = trials.front();
  EXPECT_GT(t["path_length_u"].get<double>(), 0.0);
  EXPECT_GT(t["e_h_N_u"].get<double>(), 0.0);
  EXPECT_GT(t["felt_force_max_N"].get<double>(), 0.0);
  EXPECT_LE(t["felt_force_p95_N"].get<double>(), t["felt_force_max_N"].get<double>());
  // the original game has no pits, so no clearance from one
  if (std::string(game) == "original") {
    EXPECT_TRUE(t["pit_clearance_min_u"].is_null());
  } else {
    EXPECT_GT(t["pit_clearance_min_u"].get<double>(), 0.0);
    EXPECT_LT(t["pit_clearance_min_u"].get<double>(), 20.0);
  }
  // the CSV's cells are the JSON's numbers, printed alike
  const Result csv = run_hapticboard("measure " + quoted(dir / "log.csv") + " --events " +
                                     quoted(dir / "events.jsonl") + " --format csv");
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream in(csv.out);
  std::string header;
  std::string row;
  std::getline(in, header);
  std::getline(in, row);
  const auto names = csv_cells(header);
  const auto cells = csv_cells(row);
  ASSERT_EQ(names.size(), cells.size());
  for (const char* key :
       {"completion_time_s", "path_deviation_u2", "itae_u_s2", "eta_total", "w_total_N_u",
        "disagreement_impulse_N_s", "spring_energy_N_u_s", "pit_clearance_min_u"}) {
    const auto at = std::find(names.begin(), names.end(), key) - names.begin();
    ASSERT_LT(static_cast<std::size_t>(at), names.size()) << key;
    EXPECT_EQ(cells[static_cast<std::size_t>(at)], t[key].dump()) << key;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCondition, MeasureAgrees,
    ::testing::Values(std::pair{"original", "NG"}, std::pair{"original", "EC"},
                      std::pair{"original", "RE"}, std::pair{"original", "VHC"},
                      std::pair{"modified", "NG"}, std::pair{"modified", "EC"},
                      std::pair{"modified", "RE"}, std::pair{"modified", "VHC"}),
    [](const auto& test) { return std::string(test.param.first) + "_" + test.param.second; });

TEST(MeasureCli, ABadFieldOfTheLogIsOneLineNamingFileLineAndColumn) {
  const fs::path dir = fresh_dir("measure_bad_field");
  record_run(dir, "modified", "EC");
  std::string log = read_file(dir / "log.csv");
  // the third line's first field (t) made no number
  const auto second = log.find('\n', log.find('\n') + 1) + 1;
  log.replace(second, log.find(',', second) - second, "oops");
  write_file(dir / "log.csv", log);
  const Result r = run_hapticboard("measure " + quoted(dir / "log.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("log.csv:3: t: not a number: 'oops'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_TRUE(r.out.empty());
  fs::remove_all(dir);
}

TEST(MeasureCli, MissingEventsAndABadFormatAreRefused) {
  const fs::path dir = fresh_dir("measure_refused");
  write_file(dir / "log.csv", "t\n0\n");
  Result r = run_hapticboard("measure " + quoted(dir / "log.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("events.jsonl: --events: no events file beside the log"), std::string::npos)
      << r.err;
  r = run_hapticboard("measure " + quoted(dir / "log.csv") + " --format xml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--format: expected csv or json, not 'xml'"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
