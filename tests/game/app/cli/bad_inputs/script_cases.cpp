// Stylus scripts (--stylus scripted:PATH): headers, rows, numbers, times.
#include "bad_case.h"

namespace hb::test {
namespace {

BadCase script(const std::string& name, const std::string& text,
               std::vector<std::string> expected) {
  return {
      name, {{"s.csv", text}}, "run --stylus scripted:@s.csv --duration 1", std::move(expected)};
}

}  // namespace

std::vector<BadCase> script_cases() {
  return {
      script("script_word", "t,x,z\n0,0,0\n1,zero,0\n", {"s.csv:3", "x", "not a finite number"}),
      script("script_two_columns", "t,x,z\n0,0,0\n1,0\n", {"s.csv:3", "row", "3 columns"}),
      script("script_four_columns", "t,x,z\n0,0,0,0\n", {"s.csv:2", "row", "3 columns"}),
      script("script_goes_back", "t,x,z\n0,0,0\n2,0,0\n1,0,0\n",
             {"s.csv:4", "t", "does not increase"}),
      script("script_repeats", "t,x,z\n0,0,0\n0,1,0\n", {"s.csv:3", "t", "does not increase"}),
      script("script_negative_time", "t,x,z\n-1,0,0\n", {"s.csv:2", "t", "negative"}),
      script("script_empty", "", {"s.csv:1", "empty script"}),
      script("script_header_only", "t,x,z\n", {"s.csv:2", "empty script"}),
      script("script_bad_header", "time,x,z\n0,0,0\n", {"s.csv:1", "header"}),
      script("script_mixed_header", "t,x,fz\n0,0,0\n", {"s.csv:1", "header"}),
      script("script_force_inf", "t,fx,fz\n0,inf,0\n", {"s.csv:2", "fx"}),
      script("script_force_nan", "t,fx,fz\n0,0,nan\n", {"s.csv:2", "fz"}),
      script("script_overflow", "t,x,z\n0,1e999,0\n", {"s.csv:2", "x"}),
      script("script_time_word", "t,x,z\nnow,0,0\n", {"s.csv:2", "t"}),
      script("script_time_empty", "t,x,z\n,0,0\n", {"s.csv:2", "t"}),
      script("script_semicolons", "t;x;z\n0;0;0\n", {"s.csv:1", "header"}),
      script("script_long_field", "t,x,z\n0," + std::string(100000, '9') + "x,0\n",
             {"s.csv:2", "x", "(100001 characters)"}),
      script("script_long_header", std::string(100000, 'h') + "\n0,0,0\n",
             {"s.csv:1", "header", "(100000 characters)"}),
      {"script_missing",
       {},
       "run --stylus scripted:@nope.csv --duration 1",
       {"nope.csv", "cannot open"}},
      {"script_is_folder",
       {{"adir/x", ""}},
       "run --stylus scripted:@adir --duration 1",
       {"adir", "not a regular file"}},
  };
}

}  // namespace hb::test
