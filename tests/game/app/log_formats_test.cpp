// The log's writers and their one reader source (game/app/log_writer.h,
// log_source.h): the same samples written as .csv, .csv.zst, .h5 and
// .delta.h5 read back as the same CSV text, so every reader gives the same
// results; the .h5 and .delta.h5 store a column equal to an earlier one once
// (log_h5.h), each with its own pipeline of filters.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "game/app/log_csv.h"
#include "game/app/log_h5.h"
#include "game/app/log_reader.h"
#include "game/app/log_source.h"
#include "game/app/log_writer.h"
#include "game/input_error.h"

namespace hb::game {
namespace {

using namespace hb::game::app;
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hb_log_formats_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// awkward numbers in every column kind: thirds, tiny and huge values, -0,
// an empty countdown on odd ticks; more rows than two HDF5 chunks
Sample sample_at(int k) {
  Sample s;
  s.t_s = k / 1000.0;
  s.hip_u = {std::sin(k * 0.001) / 3.0, -2.0e-17 * k};
  s.nip_u = {k * 0.1, -0.0};
  s.ball_u = {1e300 / (k + 1), 6.02e23};
  s.f_hip_N = {0.1 + 0.2 * k, std::cos(k * 0.37)};
  s.game.trial = 1 + k / 7000;
  s.game.target = k % 4;
  s.game.countdown = k % 2 == 0 ? (k / 2) % 10 + 1 : -1;
  s.roles.state = {static_cast<std::uint8_t>(1 + k % 4),
                   static_cast<std::uint8_t>(1 + (k / 3) % 4)};
  s.roles.icon_robot = (k % 500) / 500.0;
  s.roles.icon_human = 1.0 - s.roles.icon_robot;
  return s;
}

constexpr int kRows = 20000;

// where two texts first differ, for the failure's message
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const std::size_t from = i < 80 ? 0 : i - 80;
  // appended, not added: GCC 12 warns falsely (-Wrestrict) on "..." + string
  std::string m("at byte ");
  m.append(std::to_string(i)).append(":\n").append(a.substr(from, 160));
  return m.append("\n---\n").append(b.substr(from, 160));
}

void write_log(const fs::path& path, const char* end_reason) {
  const std::unique_ptr<LogWriter> log =
      open_log(path.string(), {{"t", 0.0}, {"type", "run"}, {"seed", 7u}, {"condition", "VHC"}});
  for (int k = 0; k < kRows; ++k) log->write(sample_at(k));
  if (end_reason != nullptr) log->mark_end(end_reason, (kRows - 1) / 1000.0);
  log->commit();
}

constexpr const char* kFormats[] = {"a.csv", "a.csv.zst", "a.h5", "a.delta.h5"};

TEST(LogFormats, EveryFormatReadsAsTheSameCsvText) {
  const fs::path dir = fresh_dir("same_text");
  for (const char* reason : {static_cast<const char*>(nullptr), "interrupted"}) {
    for (const char* name : kFormats) write_log(dir / name, reason);
    const std::string csv = bytes_of(dir / "a.csv");
    ASSERT_GT(csv.size(), 1000000u);
    EXPECT_EQ(read_log_text((dir / "a.csv").string()), csv);
    for (const char* name : {"a.csv.zst", "a.h5", "a.delta.h5"}) {
      const std::string text = read_log_text((dir / name).string());
      EXPECT_TRUE(text == csv) << name << " " << first_difference(text, csv);
    }
    EXPECT_EQ(csv.find("# run ended") != std::string::npos, reason != nullptr);
  }
  fs::remove_all(dir);
}

TEST(LogFormats, EveryFormatGivesTheSameFrameStates) {
  const fs::path dir = fresh_dir("same_frames");
  for (const char* name : kFormats) write_log(dir / name, "max_time");
  const auto csv = read_frame_states((dir / "a.csv").string());
  ASSERT_EQ(csv.size(), static_cast<std::size_t>(kRows));
  for (const char* name : {"a.csv.zst", "a.h5", "a.delta.h5"}) {
    const auto other = read_frame_states((dir / name).string());
    ASSERT_EQ(other.size(), csv.size()) << name;
    for (std::size_t k = 0; k < csv.size(); ++k) {
      ASSERT_EQ(other[k].t_s, csv[k].t_s) << name << " row " << k;
      ASSERT_EQ(other[k].hip_u, csv[k].hip_u) << name << " row " << k;
      ASSERT_EQ(other[k].ball_u, csv[k].ball_u) << name << " row " << k;
      ASSERT_EQ(other[k].countdown, csv[k].countdown) << name << " row " << k;
      ASSERT_EQ(other[k].role_z, csv[k].role_z) << name << " row " << k;
      ASSERT_EQ(other[k].icon_robot, csv[k].icon_robot) << name << " row " << k;
    }
  }
  fs::remove_all(dir);
}

// rows per chunk of the .h5 in the link tests: many chunks from few rows
constexpr std::size_t kSmallChunk = 1000;
constexpr int kLinkRows = 5500;
// tau_l_z leaves tau_l_x in the third chunk, below_z leaves below_x in the
// last, partial one (written at commit); the cue starts in the third chunk
constexpr int kTauApartAt = 2500;
constexpr int kBelowApartAt = 5400;
constexpr int kCueFrom = 2300;

// columns equal to an earlier one for the whole log or until some chunk,
// two that part from an earlier one together, and two equal in value but
// not in unit
Sample linked_sample_at(int k) {
  Sample s = sample_at(k);
  const double k_hn = 0.05 + (k % 300) * 0.001;
  s.stiffness.k_hn_N_per_u = {k_hn, k_hn};
  s.roles.tau_low_N = {k * 1e-3, k < kTauApartAt ? k * 1e-3 : -1.0};
  const double below = (k % 500) / 500.0;
  s.roles.fraction_below = {below, k < kBelowApartAt ? below : 1.0};
  // 0 as f_cip_x is, then the cue; f_out_y is always the cue
  s.roles.cue_y_N = k < kCueFrom ? 0.0 : std::sin(k * 0.1);
  s.roles.f_out_N = {1.0 / (k + 1), s.roles.cue_y_N, 0.5};
  s.tilt_rad.x() = k / 7.0;
  s.roles.tau_high_N.x() = k / 7.0;
  return s;
}

std::map<std::string, H5ColumnLayout> layout_by_name(const fs::path& h5) {
  std::map<std::string, H5ColumnLayout> out;
  for (const H5ColumnLayout& c : read_h5_layout(h5.string())) out[c.name] = c;
  return out;
}

// the .h5 (shuffle, deflate) and the .delta.h5 (delta first)
class H5Pipelines : public ::testing::TestWithParam<H5Pipeline> {};

INSTANTIATE_TEST_SUITE_P(LogFormats, H5Pipelines,
                         ::testing::Values(H5Pipeline::kShuffleDeflate,
                                           H5Pipeline::kDeltaShuffleDeflate));

TEST_P(H5Pipelines, AColumnEqualToAnEarlierOneIsStoredOnceAsAHardLink) {
  const fs::path dir = fresh_dir("links");
  const std::unique_ptr<LogWriter> csv = open_log((dir / "a.csv").string(), {});
  const std::unique_ptr<LogWriter> h5 =
      open_h5_log((dir / "a.h5").string(), {}, GetParam(), kSmallChunk);
  for (int k = 0; k < kLinkRows; ++k) {
    csv->write(linked_sample_at(k));
    h5->write(linked_sample_at(k));
  }
  csv->commit();
  h5->commit();
  const auto layout = layout_by_name(dir / "a.h5");
  ASSERT_EQ(layout.size(), log_columns().size());
  // equal for the whole log, and the same unit: a second name
  EXPECT_EQ(layout.at("k_hn_z").same_as, "k_hn_x");
  EXPECT_EQ(layout.at("f_cip_z").same_as, "f_cip_x");  // both 0 throughout
  // both were f_cip_x's (0) until the cue started
  EXPECT_EQ(layout.at("f_out_y").same_as, "cue_y");
  // apart from some chunk on, or never equal: its own dataset
  for (const char* own : {"t", "k_hn_x", "tau_l_z", "below_z", "role_z", "cue_y"}) {
    EXPECT_EQ(layout.at(own).same_as, "") << own;
  }
  // equal values in another unit: the "unit" attribute would be wrong
  EXPECT_EQ(layout.at("tau_u_x").same_as, "");
  // every dataset's filters in the pipeline's order (HDF5's ids: 305 the
  // delta, 2 the shuffle, 1 deflate), deflate at level 3 (.h5) or 4
  const bool plain = GetParam() == H5Pipeline::kShuffleDeflate;
  const std::vector<int> filters = plain ? std::vector<int>{2, 1} : std::vector<int>{305, 2, 1};
  for (const auto& [name, c] : layout) {
    EXPECT_TRUE(c.float64) << name;
    EXPECT_EQ(c.filters, filters) << name;
    EXPECT_EQ(c.deflate_level, plain ? 3u : 4u) << name;
  }
  // and every column reads back as the CSV holds it
  const std::string text = bytes_of(dir / "a.csv");
  const std::string from_h5 = read_log_text((dir / "a.h5").string());
  EXPECT_TRUE(from_h5 == text) << first_difference(from_h5, text);
  fs::remove_all(dir);
}

TEST_P(H5Pipelines, NoRowsGiveEveryColumnItsOwnEmptyDataset) {
  const fs::path dir = fresh_dir("no_rows");
  open_h5_log((dir / "a.h5").string(), {}, GetParam(), kSmallChunk)->commit();
  for (const H5ColumnLayout& c : read_h5_layout((dir / "a.h5").string())) {
    EXPECT_EQ(c.same_as, "") << c.name;
  }
  EXPECT_EQ(read_log_text((dir / "a.h5").string()), log_header() + "\n");
  fs::remove_all(dir);
}

TEST_P(H5Pipelines, OneRowReadsAsTheCsvHoldsIt) {
  const fs::path dir = fresh_dir("one_row");
  const std::unique_ptr<LogWriter> csv = open_log((dir / "a.csv").string(), {});
  const std::unique_ptr<LogWriter> h5 =
      open_h5_log((dir / "a.h5").string(), {}, GetParam(), kSmallChunk);
  csv->write(sample_at(3));
  h5->write(sample_at(3));
  csv->commit();
  h5->commit();
  const std::string text = bytes_of(dir / "a.csv");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(read_log_text((dir / "a.h5").string()), text);
  fs::remove_all(dir);
}

TEST(LogFormats, TheDeltaH5IsChosenByItsExtension) {
  const fs::path dir = fresh_dir("delta_extension");
  const std::pair<const char*, bool> files[] = {
      {"a.h5", false}, {"a.delta.h5", true}, {"b.DELTA.H5", true}, {"c.delta.h5.h5", false}};
  for (const auto& [name, delta] : files) {
    write_log(dir / name, nullptr);
    for (const H5ColumnLayout& c : read_h5_layout((dir / name).string())) {
      EXPECT_EQ(!c.filters.empty() && c.filters.front() == 305, delta) << name << " " << c.name;
    }
  }
  fs::remove_all(dir);
}

TEST(LogFormats, AnUncommittedLogLeavesNothing) {
  const fs::path dir = fresh_dir("uncommitted");
  for (const char* name : kFormats) {
    const std::unique_ptr<LogWriter> log = open_log((dir / name).string(), {});
    for (int k = 0; k < 10000; ++k) log->write(sample_at(k));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(LogFormats, AnotherExtensionIsRefusedNamingThePath) {
  for (const char* path :
       {"/tmp/x.txt", "/tmp/x.zst", "/tmp/x.hdf5", "/tmp/x.csv.gz", "/tmp/x.delta.hdf5"}) {
    try {
      (void)open_log(path, {});
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), "--log");
    }
  }
  EXPECT_FALSE(fs::exists("/tmp/x.txt"));
}

// a broken file is one line naming it, the field when there is one
void expect_refused(const fs::path& path, const std::string& reason_part) {
  try {
    (void)read_frame_states(path.string());
    ADD_FAILURE() << path << " was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

TEST(LogFormats, ATruncatedZstIsRefused) {
  const fs::path dir = fresh_dir("truncated_zst");
  write_log(dir / "a.csv.zst", nullptr);
  fs::resize_file(dir / "a.csv.zst", fs::file_size(dir / "a.csv.zst") - 100);
  expect_refused(dir / "a.csv.zst", "truncated");
  std::ofstream(dir / "plain.csv.zst") << "t,hip_x\n0,1\n";
  expect_refused(dir / "plain.csv.zst", "not a zstd stream");
  std::ofstream(dir / "empty.csv.zst");
  expect_refused(dir / "empty.csv.zst", "truncated");
  fs::remove_all(dir);
}

TEST(LogFormats, ACorruptOrForeignH5IsRefused) {
  const fs::path dir = fresh_dir("corrupt_h5");
  write_log(dir / "a.h5", nullptr);
  fs::copy_file(dir / "a.h5", dir / "cut.h5");
  fs::resize_file(dir / "cut.h5", fs::file_size(dir / "a.h5") / 2);
  expect_refused(dir / "cut.h5", "");
  std::ofstream(dir / "text.h5") << "t,hip_x\n0,1\n";
  expect_refused(dir / "text.h5", "not an HDF5 file");
  expect_refused(dir / "missing.h5", "cannot open");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hb::game
