// The real-time run as a user starts it: timing report, interrupts, and the
// network device bridged from the reference client.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace hb::test {
namespace {

const std::string kSource = HB_SOURCE_DIR;

// the rows of a log, without its header and its end mark
std::size_t rows_of(const std::string& csv) {
  const auto lines = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n'));
  return lines - 1 - (csv.find("\n#") != std::string::npos ? 1 : 0);
}

// every row has as many fields as the header; a run that did not end as
// asked ends with one '#' line saying how (docs/log-format.md)
bool whole_rows(const std::string& csv) {
  std::size_t expected = 0;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) return false;  // a cut row
    if (csv[start] == '#') return end + 1 == csv.size();
    const auto fields = std::count(csv.begin() + static_cast<long>(start),
                                   csv.begin() + static_cast<long>(end), ',');
    if (expected == 0) expected = static_cast<std::size_t>(fields);
    if (static_cast<std::size_t>(fields) != expected) return false;
    start = end + 1;
  }
  return expected > 0;
}

// "0-2,5" -> {0, 1, 2, 5}
std::vector<int> cpus_in(const std::string& list) {
  std::vector<int> cpus;
  std::size_t at = 0;
  while (at < list.size()) {
    std::size_t end = list.find(',', at);
    if (end == std::string::npos) end = list.size();
    const std::string part = list.substr(at, end - at);
    const std::size_t dash = part.find('-');
    const int first = std::stoi(part.substr(0, dash));
    const int last = dash == std::string::npos ? first : std::stoi(part.substr(dash + 1));
    for (int c = first; c <= last; ++c) cpus.push_back(c);
    at = end + 1;
  }
  return cpus;
}

TEST(RealtimeCli, FiveSecondsWithTheSimulatedPlayerOnTime) {
  const auto dir = fresh_dir("rt");
  const Result r = run_hapticboard(
      "run --stylus simulated --condition VHC --realtime --duration 5"
      " --log " +
      quoted(dir / "log.csv") + " --summary " + quoted(dir / "s.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(read_file(dir / "s.json"));
  const auto& rt = s["realtime"];
  EXPECT_EQ(rt["ticks"].get<int>(), 5000);
  EXPECT_EQ(rows_of(read_file(dir / "log.csv")), 5000u);  // the log's timestamps: 0 .. 4.999
  EXPECT_EQ(rt["ring_dropped"].get<int>(), 0);
  // Timing that decides the test is what a stall of the machine cannot spoil
  // (the shares of ticks on time are the benchmark's, docs/performance.md:
  // overruns on this VM: 0.4-2.5% in the empty-tick floor runs, 6.3% in one CI run): the median
  // period error, and the fixed grid, on which the first start and the last are ticks - 1 + skipped
  // periods apart to within 25 ms (a loop on relative deadlines drifts by its tick's run time every
  // tick: 45-82 ms measured over these 5000 ticks)
  const double ticks = rt["ticks"].get<double>();
  const double skipped = rt["skipped_deadlines"].get<double>();
  EXPECT_NEAR(rt["period_mean_us"].get<double>() * (ticks - 1.0), (ticks - 1.0 + skipped) * 1000.0,
              25'000.0)
      << rt.dump();
  EXPECT_LE(rt["period_error_p50_us"].get<double>(), 20.0) << rt.dump();
  EXPECT_LE(rt["period_error_p99_us"].get<double>(), rt["period_error_max_us"].get<double>());
  // the other threads keep off the servo's core (docs/realtime.md), when there is another
  const std::vector<int> others = cpus_in(rt["other_cpus"].get<std::string>());
  EXPECT_FALSE(others.empty()) << rt.dump();
  const int servo = rt["cpu"].get<int>();
  if (servo >= 0 && others != std::vector<int>{servo}) {
    EXPECT_EQ(std::count(others.begin(), others.end(), servo), 0) << rt.dump();
  }
  EXPECT_NE(r.out.find("real-time: 5000 ticks"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(RealtimeCli, InterruptKeepsWholeRowsAndSaysSo) {
  for (const std::string mode : {"--realtime --duration 60", "--trials 200 --max-time 100000"}) {
    const auto dir = fresh_dir("interrupt");
    const pid_t pid = spawn_hapticboard(
        "run --stylus simulated --condition RE " + mode + " --log " + quoted(dir / "log.csv") +
        " --events " + quoted(dir / "e.jsonl") + " --summary " + quoted(dir / "s.json"));
    ::usleep(1500 * 1000);
    ::kill(pid, SIGINT);
    EXPECT_EQ(wait_exit_status(pid), 130) << mode;
    const std::string log = read_file(dir / "log.csv");
    EXPECT_GT(rows_of(log), 500u) << mode;
    EXPECT_TRUE(whole_rows(log)) << mode;
    const auto s = nlohmann::json::parse(read_file(dir / "s.json"));
    EXPECT_EQ(s["ended"], "interrupted") << mode;
    std::filesystem::remove_all(dir);
  }
}

TEST(RealtimeCli, NetworkDeviceDrivesTheHipAndItsSilenceEndsTheRun) {
  const auto dir = fresh_dir("udp");
  const int port = 47000 + static_cast<int>(::getpid() % 1000);
  const pid_t game = spawn_hapticboard(
      "run --stylus udp:" + std::to_string(port) + " --realtime --duration 30 --log " +
      quoted(dir / "log.csv") + " --events " + quoted(dir / "e.jsonl") + " --summary " +
      quoted(dir / "s.json"));
  ::usleep(500 * 1000);
  const std::string client = "python3 '" + kSource + "/scripts/udp-reference-client' --port " +
                             std::to_string(port) + " --duration 2 --circle 40 --bad huge:5 > " +
                             quoted(dir / "client.txt") + " 2>&1";
  EXPECT_EQ(std::system(client.c_str()), 0);
  // the client stopped: the device times out, the force goes to zero, the run ends
  EXPECT_EQ(wait_exit_status(game), 1);
  const std::string log = read_file(dir / "log.csv");
  EXPECT_TRUE(whole_rows(log));
  EXPECT_GT(rows_of(log), 1500u);
  EXPECT_LT(rows_of(log), 4000u);
  // the positions sent (a 40 mm circle) arrive as HIP positions away from the centre:
  // at t = 1.5 s the HIP (columns 2 and 3) is more than 5 u out
  const std::size_t row = log.find("\n1.5,");
  ASSERT_NE(row, std::string::npos);
  const std::size_t x_at = row + 5, z_at = log.find(',', x_at) + 1;
  const double hip_x = std::stod(log.substr(x_at, 24)), hip_z = std::stod(log.substr(z_at, 24));
  EXPECT_GT(std::hypot(hip_x, hip_z), 5.0) << hip_x << ", " << hip_z;
  EXPECT_NE(read_file(dir / "e.jsonl").find("the device stopped sending"), std::string::npos);
  EXPECT_NE(read_file(dir / "client.txt").find("force"), std::string::npos);
  // every 5th datagram was 1e308 away: dropped and counted in the summary, the others drove the HIP
  const auto udp = nlohmann::json::parse(read_file(dir / "s.json"))["realtime"]["udp"];
  EXPECT_GT(udp["out_of_workspace"].get<int>(), 100) << udp.dump();
  EXPECT_EQ(udp["dropped"], udp["out_of_workspace"]) << udp.dump();
  EXPECT_GT(udp["received"].get<int>(), 3 * udp["out_of_workspace"].get<int>()) << udp.dump();
  // the recorded HIP replayed with the same options gives the log back byte for
  // byte, its end mark included: the replayed log ends where the device fell silent
  const Result replay =
      run_hapticboard("run --stylus replay:" + quoted(dir / "log.csv") +
                      " --realtime --duration 30 --log " + quoted(dir / "replay.csv"));
  EXPECT_EQ(replay.status, 1) << replay.err;
  EXPECT_EQ(read_file(dir / "replay.csv"), log);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
