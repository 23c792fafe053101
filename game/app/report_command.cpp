#include "game/app/report_command.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "game/app/atomic_file.h"
#include "game/app/exit_status.h"
#include "game/app/log_format.h"
#include "game/app/log_source.h"
#include "game/assets_dir.h"
#include "game/input_error.h"

extern char** environ;

namespace hb::game::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> rscript_arguments(const ReportOptions& o, const std::string& script) {
  std::vector<std::string> argv = {"Rscript", "--vanilla", script, "--in", o.input};
  const std::pair<const char*, const std::string*> valued[] = {{"--out", &o.out},
                                                               {"--measures", &o.measures},
                                                               {"--cases", &o.cases},
                                                               {"--responses", &o.responses},
                                                               {"--log", &o.log}};
  for (const auto& [flag, value] : valued) {
    if (value->empty()) continue;
    argv.emplace_back(flag);
    argv.push_back(*value);
  }
  if (o.no_outliers) argv.emplace_back("--no-outliers");
  argv.emplace_back("--questionnaires");
  argv.push_back((fs::path(assets_dir()) / "questionnaires").string());
  return argv;
}

}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportOptions& o) {
  CLI::App* report =
      app.add_subcommand("report", "the thesis's statistics, tables and figures of a study");
  report->add_option("input", o.input, "a study's folder (its trials.csv) or a CSV")->required();
  report->add_option("--measures", o.measures,
                     "measures to test, comma-separated, or 'all' (default: the thesis's)");
  report->add_flag("--no-outliers", o.no_outliers,
                   "main tests without the outlier rule (it is shown the other way too)");
  report
      ->add_option("--cases", o.cases,
                   "what the tests take as a case: subject (trials averaged, the default) or "
                   "trial (each subject x trial, as the thesis's SPSS analysis did)")
      ->check(CLI::IsMember({"subject", "trial"}));
  report->add_option("--out", o.out, "the report's folder (default: report/ beside the input)");
  report->add_option("--responses", o.responses,
                     "questionnaire responses (default: responses.csv in the study's folder)");
  report->add_option(
      "--log", o.log,
      "a run's --log (.csv, .csv.zst, .h5 or .delta.h5) for the force and role state "
      "figure");
  return report;
}

std::string analysis_dir() {
  const char* env = std::getenv("HAPTICBOARD_ANALYSIS");
  if (env != nullptr && *env != '\0') return env;
  return (fs::path(assets_dir()).parent_path() / "scripts" / "analysis")
      .lexically_normal()
      .string();
}

int run_and_wait(const std::vector<std::string>& argv, const std::string& what_to_install) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) {
    throw std::runtime_error("cannot run " + argv[0] + " (" + std::strerror(rc) + "): install " +
                             what_to_install + " (scripts/install-deps)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + " failed");
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return kExitRuntime;
}

namespace {

// a compressed log (.csv.zst, .h5, .delta.h5) given to the report, as the
// CSV the R code reads: decoded by the program's own reader into a temporary
// folder, removed when the report is done
class DecodedLog {
 public:
  explicit DecodedLog(const std::string& log) {
    const LogFormat format = log.empty() ? LogFormat::kCsv : log_format_of(log);
    if (format == LogFormat::kCsv || format == LogFormat::kUnknown) return;
    const std::string text = read_log_text(log);
    std::string pattern = (fs::temp_directory_path() / "hapticboard-report-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary folder");
    dir_ = pattern;
    path_ = (fs::path(dir_) / (fs::path(log).stem().string() + ".csv")).string();
    AtomicFile f(path_);
    f.write(text);
    f.commit();
  }
  ~DecodedLog() {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  DecodedLog(const DecodedLog&) = delete;
  DecodedLog& operator=(const DecodedLog&) = delete;
  // the CSV to read, or empty when the log was one already
  const std::string& path() const noexcept { return path_; }

 private:
  std::string dir_;
  std::string path_;
};

}  // namespace

int run_report(const ReportOptions& o) {
  const fs::path script = fs::path(analysis_dir()) / "report.R";
  if (!fs::is_regular_file(script)) {
    throw InputError(script.string(), 0, "",
                     "the report's R code is not there (set HAPTICBOARD_ANALYSIS to its folder)");
  }
  const DecodedLog decoded(o.log);
  ReportOptions with_csv = o;
  if (!decoded.path().empty()) with_csv.log = decoded.path();
  return run_and_wait(rscript_arguments(with_csv, script.string()), "r-base-core");
}

}  // namespace hb::game::app
