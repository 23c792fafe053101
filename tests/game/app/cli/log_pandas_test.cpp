// pandas, as a researcher loads a log: the .csv.zst log reads "as it is"
// (pandas.read_csv decompresses it by its extension, with Debian's
// python3-zstandard) and gives the same table as the .csv of the same run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_harness.h"

namespace hb::test {
namespace {

TEST(LogPandas, TheZstdLogReadsAsItIsAndEqualsTheCsv) {
  const auto dir = fresh_dir("pandas");
  for (const char* ext : {"csv", "csv.zst"}) {
    const Result r = run_hapticboard("run --stylus simulated --condition VHC --duration 3 --log " +
                                     quoted(dir / (std::string("log.") + ext)));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string script =
      "import pandas as pd, sys\n"
      "a = pd.read_csv(sys.argv[1], comment='#')\n"
      "b = pd.read_csv(sys.argv[2], comment='#')\n"
      "assert len(a) == 3000 and len(a.columns) > 40, (len(a), len(a.columns))\n"
      "assert a.equals(b), 'the tables differ'\n"
      "print('rows', len(a))\n";
  write_file(dir / "check.py", script);
  const std::string cmd = "/usr/bin/python3 " + quoted(dir / "check.py") + " " +
                          quoted(dir / "log.csv.zst") + " " + quoted(dir / "log.csv") + " > " +
                          quoted(dir / "out.txt") + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "out.txt");
  EXPECT_EQ(read_file(dir / "out.txt"), "rows 3000\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
