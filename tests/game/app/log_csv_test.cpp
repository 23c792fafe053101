#include "game/app/log_csv.h"

#include <charconv>
#include <fstream>

#include <gtest/gtest.h>

#include "game/app/log_reader.h"
#include "game/frame_state.h"
#include "game/text_file.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

TEST(LogCsv, HeaderNamesTheRequiredColumns) {
  const std::string h = log_header();
  const auto names = split(h, ',');
  for (const char* required :
       {"t",        "hip_x",   "hip_z",   "nip_x",   "nip_z",   "cip_x",   "cip_z",   "ball_x",
        "ball_z",   "ball_vx", "ball_vz", "f_hip_x", "f_hip_z", "f_cip_x", "f_cip_z", "f_ball_x",
        "f_ball_z", "k_hn_x",  "k_hn_z",  "k_cn_x",  "k_cn_z",  "tilt_x",  "tilt_z"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
}

TEST(LogCsv, NumbersRoundTripExactly) {
  Sample s;
  s.t_s = 0.009;
  s.hip_u = {1.0 / 3.0, -2.0e-17};
  s.f_cip_N = {6.02e23, 0.1 + 0.2};
  char row[2048];
  const std::size_t n = format_log_row(s, row, sizeof row);
  const auto fields = split(std::string_view(row, n), ',');
  ASSERT_EQ(fields.size(), split(log_header(), ',').size());
  EXPECT_EQ(fields[0], "0.009");
  const auto back = [](std::string_view f) {
    double v = 0;
    std::from_chars(f.data(), f.data() + f.size(), v);
    return v;
  };
  EXPECT_EQ(back(fields[1]), 1.0 / 3.0);
  EXPECT_EQ(back(fields[2]), -2.0e-17);
  EXPECT_EQ(back(fields[13]), 6.02e23);
  EXPECT_EQ(back(fields[14]), 0.1 + 0.2);
}

// every column a frame needs reads back from the writer's own row into the
// frame the live video draws (the one list, game/log_csv.h)
TEST(LogCsv, ARowReadsBackIntoTheFrameItWasWrittenFrom) {
  Sample s;
  s.t_s = 1.25;
  s.hip_u = {1.0 / 3.0, -2.5};
  s.nip_u = {0.1, 0.2};
  s.cip_u = {-0.3, 0.4};
  s.ball_u = {5.5, -6.5};
  s.f_hip_N = {0.7, -0.8};
  s.f_cip_N = {0.9, 1.1};
  s.tilt_rad = {0.01, -0.02};
  s.path_point_u = {12.0, -13.0};
  s.game.trial = 3;
  s.game.target = 2;
  s.game.countdown = 7;
  s.game.in_pit = 1;
  s.game.targets[0] = TargetState::kDone;
  s.game.targets[4] = TargetState::kDone;
  s.roles.state = {2, 3};
  s.roles.icon_robot = 0.75;
  s.roles.icon_human = 0.25;
  Sample later = s;
  later.t_s = 1.5;
  later.game.countdown = -1;  // an empty field
  char row[2048];
  std::string text = log_header() + "\n# a comment line is skipped\n";
  for (const Sample& x : {s, later})
    text += std::string(row, format_log_row(x, row, sizeof row)) + "\n";
  const std::string path = ::testing::TempDir() + "log_round_trip.csv";
  std::ofstream(path, std::ios::binary) << text;
  const std::vector<FrameState> back = read_frame_states(path);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const FrameState want = frame_state_of(i == 0 ? s : later);
    const FrameState& got = back[i];
    EXPECT_EQ(got.t_s, want.t_s);
    EXPECT_EQ(got.ball_u, want.ball_u);
    EXPECT_EQ(got.tilt_rad, want.tilt_rad);
    EXPECT_EQ(got.hip_u, want.hip_u);
    EXPECT_EQ(got.nip_u, want.nip_u);
    EXPECT_EQ(got.cip_u, want.cip_u);
    EXPECT_EQ(got.path_point_u, want.path_point_u);
    EXPECT_EQ(got.f_hip_N, want.f_hip_N);
    EXPECT_EQ(got.f_cip_N, want.f_cip_N);
    EXPECT_EQ(got.trial, want.trial);
    EXPECT_EQ(got.target, want.target);
    EXPECT_EQ(got.done_mask, want.done_mask);
    EXPECT_EQ(got.countdown, want.countdown);
    EXPECT_EQ(got.in_pit, want.in_pit);
    EXPECT_EQ(got.role_x, want.role_x);
    EXPECT_EQ(got.role_z, want.role_z);
    EXPECT_EQ(got.icon_robot, want.icon_robot);
    EXPECT_EQ(got.icon_human, want.icon_human);
  }
  EXPECT_EQ(back[0].done_mask, 0x11u);
}

}  // namespace
}  // namespace hb::game
