#pragma once
// One refused input: the files a user has, the command they type, and the
// pieces the single error line must contain. Tables of these live beside
// this header, one file per kind of input; bad_input_table_test.cpp runs
// every row through the real binary and counts them (issue 10: at least
// 200 distinct bad inputs, none accepted, none overwriting anything).
//
// In `args` and in file contents, `@NAME` stands for the quoted absolute
// path of NAME inside the case's own fresh folder, `{src}` for the source
// tree and `{bin}` for the hapticboard binary. Every case's folder starts with ok.csv, a valid
// 2-point stylus script, beside the case's own files.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace hb::test {

struct BadCase {
  BadCase() = default;
  BadCase(std::string name_, std::vector<std::pair<std::string, std::string>> files_,
          std::string args_, std::vector<std::string> expected_, int status_ = 2)
      : name(std::move(name_)),
        files(std::move(files_)),
        args(std::move(args_)),
        expected(std::move(expected_)),
        status(status_) {}

  std::string name;  // unique; letters, digits and _ only (a gtest name)
  std::vector<std::pair<std::string, std::string>> files;  // name (may hold '/'), contents
  std::string args;                                        // after `hapticboard `
  std::vector<std::string> expected;                       // pieces of the one stderr line
  int status = 2;                                          // the exit status asked for
  std::string setup;         // a shell command run in the case's folder first (links, modes)
  std::string expected_out;  // all of stdout (empty for every command but scenario's totals)
};

// gtest names a row by its name, not its bytes
inline void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

// the tables, one per kind of input (each in its own .cpp)
std::vector<BadCase> cli_option_cases();    // options of run, render, scenario
std::vector<BadCase> output_clash_cases();  // outputs against inputs and each other
std::vector<BadCase> script_cases();        // stylus CSV scripts
std::vector<BadCase> config_cases();        // --config JSON
std::vector<BadCase> level_cases();         // --level JSON
std::vector<BadCase> scenario_cases();      // scenario files
std::vector<BadCase> render_cases();        // render's log, events and level
std::vector<BadCase> study_cases();         // experiment's options and folders, log formats

}  // namespace hb::test
