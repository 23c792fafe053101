#pragma once
// `hapticboard report DIR|CSV [--measures NAMES] [--no-outliers]
// [--cases subject|trial] [--out DIR] [--responses CSV] [--log CSV]`: the
// thesis's analysis of a study (docs/report.md). The statistics, tables and
// figures are R's (afex, emmeans, ggplot2): this command finds
// scripts/analysis/report.R and runs it with Rscript, whose exit status it
// returns (2 on bad input).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hb::game::app {

struct ReportOptions {
  std::string input;  // a study's folder (its trials.csv) or a CSV
  std::string out;    // default: report/ beside the input
  std::string measures;
  bool no_outliers = false;
  // the tests' unit: "subject" (trials averaged) or "trial" (each subject x
  // trial a case, the thesis's analysis; docs/report.md "Cases")
  std::string cases = "subject";
  std::string responses;
  std::string log;
};

CLI::App* add_report_command(CLI::App& app, ReportOptions& options);

int run_report(const ReportOptions& options);

// the folder of the R analysis: $HAPTICBOARD_ANALYSIS, else
// scripts/analysis beside the assets folder (the source tree's, or the
// installed <datadir>/hapticboard/scripts/analysis)
std::string analysis_dir();

// runs `argv` (argv[0] looked up on PATH, no shell) and waits; its exit
// status, or throws std::runtime_error naming `what_to_install` when the
// program is not found
int run_and_wait(const std::vector<std::string>& argv, const std::string& what_to_install);

}  // namespace hb::game::app
