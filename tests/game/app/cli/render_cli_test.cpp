// The picture of a run: live and replayed frames, the video's format, and
// bad picture options.
#include <gtest/gtest.h>

#include <cstdio>

#include "cli_harness.h"

namespace hb::test {
namespace {

const std::string kSource = HB_SOURCE_DIR;

std::string short_run(const std::filesystem::path& dir) {
  return "run --stylus simulated --persona expert --condition VHC --duration 2 --size 320x180 "
         "--log " +
         quoted(dir / "log.csv") + " --events " + quoted(dir / "events.jsonl");
}

TEST(RenderCli, ReplayOfTheLogGivesTheLiveFrames) {
  const auto dir = fresh_dir("replay");
  ASSERT_EQ(run_hapticboard(short_run(dir) + " --overlay --frames " + quoted(dir / "live")).status,
            0);
  const Result r = run_hapticboard("render " + quoted(dir / "log.csv") + " --events " +
                                   quoted(dir / "events.jsonl") +
                                   " --size 320x180 --overlay --frames " + quoted(dir / "replay"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(entries_in(dir / "live"), 60u);  // 2 s at 30 fps
  ASSERT_EQ(entries_in(dir / "replay"), 60u);
  for (const char* f : {"frame_000001.png", "frame_000030.png", "frame_000060.png"}) {
    const std::string live = read_file(dir / "live" / f);
    EXPECT_GT(live.size(), 1000u);
    EXPECT_EQ(live, read_file(dir / "replay" / f)) << f;
  }
  std::filesystem::remove_all(dir);
}

std::string ffprobe(const std::filesystem::path& video) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,r_frame_rate,nb_read_frames -of csv=p=0 " +
      quoted(video);
  std::string out;
  if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  return out;
}

TEST(RenderCli, VideoIsH264WithDurationTimesFpsFrames) {
  const auto dir = fresh_dir("video");
  const Result r = run_hapticboard(short_run(dir) + " --fps 25 --video " + quoted(dir / "v.mp4"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ffprobe(dir / "v.mp4"), "h264,yuv420p,25/1,50\n");
  std::filesystem::remove_all(dir);
}

TEST(RenderCli, BadPictureOptionsAreBadInput) {
  const auto dir = fresh_dir("bad_picture");
  write_file(dir / "a_file", "not a folder");
  const std::string base = "run --stylus simulated --duration 1 ";
  struct Case {
    std::string args;
    const char* says;
  };
  const Case cases[] = {
      {"--size 12x", "--size"},
      {"--fps 0 --frames " + quoted(dir / "f"), "--fps"},
      {"--video " + quoted(dir / "v.mp4") + " --frames " + quoted(dir / "f"), "--video"},
      // a folder that cannot exist: its parent is a file (missing folders are made)
      {"--video " + quoted(dir / "a_file/v.mp4"), "a_file"},
  };
  for (const Case& c : cases) {
    const Result r = run_hapticboard(base + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  // the meshes and the font replaced through the config, wrongly
  write_file(dir / "bad.obj", "v 0 0 0\n");
  const std::pair<std::string, std::string> replaced[] = {
      {"ball_mesh", (dir / "none.obj").string()},
      {"cylinder_mesh", (dir / "bad.obj").string()},
      {"font", (dir / "none.ttf").string()}};
  for (const auto& [key, file] : replaced) {
    write_file(dir / "c.json", "{\"render\": {\"" + key + "\": \"" + file + "\"}}");
    const Result r = run_hapticboard(base + "--config " + quoted(dir / "c.json") + " --frames " +
                                     quoted(dir / "out"));
    EXPECT_EQ(r.status, 2) << key << "\n" << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << key;
  }
  const Result missing =
      run_hapticboard("render " + quoted(dir / "none.csv") + " --frames " + quoted(dir / "f"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("none.csv"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
