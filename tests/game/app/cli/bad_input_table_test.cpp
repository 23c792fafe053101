// Every row of the bad-input tables (bad_inputs/*.cpp) through the real
// binary: exit 2 (or the row's status), one line on stderr holding every
// expected piece, nothing on stdout (but scenario's totals), and the case's folder exactly as it
// was before the command (no file added, removed or changed).
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <set>

#include "bad_inputs/bad_case.h"
#include "cli_harness.h"

namespace hb::test {
namespace {

// risk: a longer message is no longer one readable line; the paths of the
// case folders (about 40 characters) appear in it up to three times
constexpr std::size_t kMaxLineChars = 600;

std::vector<BadCase> all_cases() {
  std::vector<BadCase> all;
  for (auto table : {cli_option_cases, output_clash_cases, script_cases, config_cases, level_cases,
                     scenario_cases, render_cases, study_cases}) {
    for (BadCase& c : table()) all.push_back(std::move(c));
  }
  return all;
}

// @NAME -> the quoted path of NAME in `dir`, {src} -> the source tree,
// {bin} -> the hapticboard binary
std::string expand(const std::string& text, const std::filesystem::path& dir, bool quote) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 5, "{src}") == 0) {
      out += HB_SOURCE_DIR;
      i += 4;
      continue;
    }
    if (text.compare(i, 5, "{bin}") == 0) {
      out += HB_BINARY;
      i += 4;
      continue;
    }
    if (text[i] != '@') {
      out += text[i];
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && text[end] != ' ' && text[end] != '"' && text[end] != ',') ++end;
    const auto p = dir / text.substr(i + 1, end - i - 1);
    out += quote ? quoted(p) : p.string();
    i = end - 1;
  }
  return out;
}

// every regular file under `dir` with its bytes, and every folder
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    files[rel] = e.is_regular_file() ? read_file(e.path()) : std::string("<dir>");
  }
  return files;
}

class BadInputTable : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInputTable, IsRefusedWithOneLineAndLeavesEverythingAsItWas) {
  const BadCase& c = GetParam();
  const auto dir = fresh_dir("table_" + c.name);
  write_file(dir / "ok.csv", "t,x,z\n0,0,0\n1,5,0\n");
  for (const auto& [name, text] : c.files) {
    std::filesystem::create_directories((dir / name).parent_path());
    write_file(dir / name, expand(text, dir, false));
  }
  if (!c.setup.empty()) {
    const std::string cmd = "cd " + quoted(dir) + " && " + expand(c.setup, dir, true);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << c.setup;
  }
  const auto before = snapshot(dir);
  const Result r = run_hapticboard(expand(c.args, dir, true));
  EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // values are quoted to 60 characters: no line grows with the input
  EXPECT_LT(r.err.size(), kMaxLineChars) << r.err.substr(0, kMaxLineChars);
  for (const std::string& piece : c.expected) {
    EXPECT_NE(r.err.find(expand(piece, dir, false)), std::string::npos)
        << "'" << piece << "' not in: " << r.err;
  }
  EXPECT_EQ(r.out, c.expected_out);
  EXPECT_EQ(snapshot(dir), before) << "the command changed its folder: " << c.args;
  std::filesystem::remove_all(dir);
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& row) {
  return row.param.name;
}

INSTANTIATE_TEST_SUITE_P(All, BadInputTable, ::testing::ValuesIn(all_cases()), case_name);

// issue 10's goal: at least 200 distinct bad inputs (same setup, command
// and files count once), every name unique
TEST(BadInputTableSize, HoldsAtLeastTwoHundredDistinctInputs) {
  std::set<std::string> names, inputs;
  for (const BadCase& c : all_cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name " << c.name;
    std::string key = c.setup + "\n" + c.args;
    for (const auto& [name, text] : c.files) key += "\n" + name + "\n" + text;
    EXPECT_TRUE(inputs.insert(key).second) << "duplicate input " << c.name;
  }
  EXPECT_GE(inputs.size(), 200u);
}

}  // namespace
}  // namespace hb::test
