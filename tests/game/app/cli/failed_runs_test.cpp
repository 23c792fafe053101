// What a run that did not end as asked leaves behind (docs/log-format.md):
// its log, events and summary, complete to the last tick, the log's last
// line saying how it ended; and render stopped by a signal as run is.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace hb::test {
namespace {

std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  const std::size_t start = text.rfind('\n', end);
  return text.substr(start + 1, end - start);
}

std::size_t lines_of(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(FailedRun, MaxTimeKeepsEveryTickAndMarksTheLogsEnd) {
  const auto dir = fresh_dir("max_time");
  const Result r = run_hapticboard(
      "run --stylus simulated --trials 1 --max-time 2 --log " + quoted(dir / "log.csv") +
      " --events " + quoted(dir / "e.jsonl") + " --summary " + quoted(dir / "s.json"));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string log = read_file(dir / "log.csv");
  // the header, 2000 ticks and the mark
  EXPECT_EQ(lines_of(log), 2002u);
  EXPECT_EQ(last_line(log), "# run ended: max_time at t = 1.999 s");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "s.json"))["ended"], "max_time");
  // hapticboard's own readers skip the mark
  const Result replay =
      run_hapticboard("render " + quoted(dir / "log.csv") + " --events " + quoted(dir / "e.jsonl") +
                      " --size 64x64 --frames " + quoted(dir / "frames"));
  EXPECT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(entries_in(dir / "frames"), 60u);
  std::filesystem::remove_all(dir);
}

TEST(FailedRun, ARunThatEndsAsAskedHasNoMark) {
  const auto dir = fresh_dir("no_mark");
  ASSERT_EQ(
      run_hapticboard("run --stylus simulated --duration 0.5 --log " + quoted(dir / "log.csv"))
          .status,
      0);
  const std::string log = read_file(dir / "log.csv");
  EXPECT_EQ(lines_of(log), 501u);
  EXPECT_EQ(log.find('#'), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(FailedRun, InterruptMarksTheLogInterrupted) {
  const auto dir = fresh_dir("interrupt_mark");
  const pid_t pid = spawn_hapticboard(
      "run --stylus simulated --trials 200 --max-time 100000 --log " + quoted(dir / "log.csv"));
  ::usleep(1000 * 1000);
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_status(pid), 130);
  EXPECT_EQ(last_line(read_file(dir / "log.csv")).rfind("# run ended: interrupted at t = ", 0), 0u);
  std::filesystem::remove_all(dir);
}

// the frames drawn before the signal are kept as a whole video; no hidden
// partial file is left beside it
TEST(RenderInterrupt, SigtermEndsWith130AndAWholeVideo) {
  const auto dir = fresh_dir("render_interrupt");
  ASSERT_EQ(run_hapticboard("run --stylus simulated --duration 120 --log " +
                            quoted(dir / "log.csv") + " --events " + quoted(dir / "e.jsonl"))
                .status,
            0);
  const pid_t pid = spawn_hapticboard("render " + quoted(dir / "log.csv") + " --events " +
                                      quoted(dir / "e.jsonl") + " --size 320x180 --video " +
                                      quoted(dir / "v.mp4"));
  // signalled once the encoder has written frames into its hidden file
  const auto partial = dir / ".v.mp4.partial.mp4";
  for (int i = 0; i < 600; ++i) {
    std::error_code ec;
    if (std::filesystem::file_size(partial, ec) > 20000 && !ec) break;
    ::usleep(100 * 1000);
  }
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit_status(pid), 130);
  // a playable video of the frames drawn: ffprobe reads its frames
  const std::string probe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 " +
      quoted(dir / "v.mp4") + " > " + quoted(dir / "frames.txt");
  ASSERT_EQ(std::system(probe.c_str()), 0);
  EXPECT_GT(std::stoi(read_file(dir / "frames.txt")), 10);
  std::filesystem::remove(dir / "frames.txt");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
