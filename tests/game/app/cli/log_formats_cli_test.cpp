// The log's formats as a user meets them (docs/log-format.md): the same run
// logged as .csv, .csv.zst, .h5 and .delta.h5 replays the same bytes,
// renders the same frames and measures the same; an experiment writes
// .delta.h5 logs with --log-format delta.h5; an interrupted .csv.zst
// still reads and ends with its mark; h5py reads the .h5, and the .delta.h5
// with the plugin on HDF5_PLUGIN_PATH (not without it), a column equal to an
// earlier one as a second name of its dataset (skipped when h5py is
// missing); bad extensions and broken files are refused with exit 2, naming
// the file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "game/app/log_h5.h"

namespace hb::test {
namespace {

namespace fs = std::filesystem;

// the modified game under VHC with the simulated player: countdowns (an
// empty field at most ticks), cues, role changes all show in the log
const char* kRun = "run --stylus simulated --condition VHC --seed 7 --duration 12 ";
const char* kFormats[] = {"log.csv", "log.csv.zst", "log.h5", "log.delta.h5"};

void record_every_format(const fs::path& dir) {
  for (const char* name : kFormats) {
    const Result r = run_hapticboard(std::string(kRun) + "--log " + quoted(dir / name) +
                                     " --events " + quoted(dir / (std::string(name) + ".jsonl")));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
  }
}

TEST(LogFormats, EachFormatReplaysTheSameBytes) {
  const auto dir = fresh_dir("log_formats_replay");
  record_every_format(dir);
  const std::string csv = read_file(dir / "log.csv");
  for (const char* name : kFormats) {
    const fs::path again = dir / (std::string("replayed_") + name + ".csv");
    const Result r =
        run_hapticboard("run --stylus replay:" + quoted(dir / name) +
                        " --condition VHC --seed 7 --duration 12 --log " + quoted(again));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(read_file(again), csv) << name;
  }
  fs::remove_all(dir);
}

std::vector<std::string> frames_of(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<std::string> bytes;
  for (const fs::path& f : files) bytes.push_back(read_file(f));
  return bytes;
}

TEST(LogFormats, EachFormatRendersTheSameFrames) {
  const auto dir = fresh_dir("log_formats_render");
  record_every_format(dir);
  std::vector<std::vector<std::string>> frames;
  for (const char* name : kFormats) {
    const fs::path out = dir / (std::string("frames_") + name);
    const Result r = run_hapticboard("render " + quoted(dir / name) + " --events " +
                                     quoted(dir / "log.csv.jsonl") +
                                     " --size 64x48 --fps 10 --overlay --frames " + quoted(out));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    frames.push_back(frames_of(out));
  }
  ASSERT_EQ(frames[0].size(), 120u);
  EXPECT_TRUE(frames[1] == frames[0]) << "csv.zst frames differ from csv";
  EXPECT_TRUE(frames[2] == frames[0]) << "h5 frames differ from csv";
  EXPECT_TRUE(frames[3] == frames[0]) << "delta.h5 frames differ from csv";
  fs::remove_all(dir);
}

TEST(LogFormats, EachFormatMeasuresTheSame) {
  const auto dir = fresh_dir("log_formats_measure");
  // a whole trial, for the measures of its row
  for (const char* name : kFormats) {
    const Result r = run_hapticboard(
        "run --stylus simulated --condition VHC --seed 5 --trials 1 --log " + quoted(dir / name) +
        " --events " + quoted(dir / (std::string(name) + ".jsonl")));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
  }
  std::vector<std::string> outs;
  for (const char* name : kFormats) {
    const Result r =
        run_hapticboard("measure " + quoted(dir / name) + " --events " +
                        quoted(dir / (std::string(name) + ".jsonl")) + " --format csv");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    outs.push_back(r.out);
  }
  // a header and the trial's row
  ASSERT_EQ(std::count(outs[0].begin(), outs[0].end(), '\n'), 2) << outs[0];
  EXPECT_NE(outs[0].find("completion_time"), std::string::npos) << outs[0];
  for (std::size_t i = 1; i < outs.size(); ++i) EXPECT_EQ(outs[i], outs[0]) << kFormats[i];
  fs::remove_all(dir);
}

// experiment --log-format delta.h5: the chosen block's log is a .delta.h5
// whose every dataset goes through the delta filter, and it measures as the
// block's summary says
TEST(LogFormats, AnExperimentWritesDeltaH5LogsWhenAsked) {
  const auto dir = fresh_dir("log_formats_experiment");
  const fs::path level = fs::path(HB_SOURCE_DIR) / "tests/game/app/cli/quick_modified.json";
  const Result r = run_hapticboard("experiment --design exp2 --level " + quoted(level) + " --out " +
                                   quoted(dir / "s") + " --log-trials EC:5 --log-format delta.h5");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path block = dir / "s" / "s001" / "b02_evaluation_EC";
  const fs::path log = block.string() + ".delta.h5";
  ASSERT_TRUE(fs::exists(log));
  EXPECT_FALSE(fs::exists(block.string() + ".h5"));
  const auto layout = game::app::read_h5_layout(log.string());
  ASSERT_FALSE(layout.empty());
  for (const auto& c : layout) EXPECT_EQ(c.filters, (std::vector<int>{305, 2, 1})) << c.name;
  const Result m =
      run_hapticboard("measure " + quoted(log) + " --events " +
                      quoted(fs::path(block.string() + ".events.jsonl")) + " --format json");
  ASSERT_EQ(m.status, 0) << m.err;
  const auto trials = nlohmann::json::parse(read_file(block.string() + ".summary.json"))["trials"];
  ASSERT_EQ(trials.size(), 5u);
  std::string expected;
  for (const auto& t : trials) expected += t.dump() + "\n";
  std::string got;
  for (std::size_t at = 0; at < m.out.size(); at = m.out.find('\n', at) + 1) {
    got += nlohmann::json::parse(m.out.substr(at, m.out.find('\n', at) - at)).dump() + "\n";
  }
  EXPECT_EQ(got, expected);
  fs::remove_all(dir);
}

std::string decompressed(const fs::path& zst) {
  const fs::path text = zst.string() + ".txt";
  const std::string cmd = "zstd -q -d -c " + quoted(zst) + " > " + quoted(text);
  if (std::system(cmd.c_str()) != 0) return "zstd -d failed";
  std::string s = read_file(text);
  fs::remove(text);
  return s;
}

std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  const std::size_t start = text.rfind('\n', end);
  return text.substr(start + 1, end - start);
}

TEST(LogFormats, AnInterruptedZstLogReadsAndEndsWithItsMark) {
  const auto dir = fresh_dir("log_formats_interrupt");
  const pid_t pid = spawn_hapticboard(
      "run --stylus simulated --trials 200 --max-time 100000 --log " + quoted(dir / "log.csv.zst"));
  ::usleep(1000 * 1000);
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_exit_status(pid), 130);
  // whole rows, then the mark, in one complete zstd frame
  const std::string text = decompressed(dir / "log.csv.zst");
  EXPECT_EQ(last_line(text).rfind("# run ended: interrupted at t = ", 0), 0u) << last_line(text);
  EXPECT_EQ(text.back(), '\n');
  // and hapticboard's own readers take it
  const Result replay = run_hapticboard("run --stylus replay:" + quoted(dir / "log.csv.zst") +
                                        " --duration 0.5 --log " + quoted(dir / "again.csv"));
  EXPECT_EQ(replay.status, 0) << replay.err;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

TEST(LogFormats, AFailedRunsH5KeepsHowItEnded) {
  const auto dir = fresh_dir("log_formats_h5_end");
  const Result r = run_hapticboard("run --stylus simulated --trials 1 --max-time 2 --log " +
                                   quoted(dir / "log.h5"));
  ASSERT_EQ(r.status, 1) << r.err;
  // the text the readers see is the CSV's: the mark last
  const Result csv = run_hapticboard("run --stylus simulated --trials 1 --max-time 2 --log " +
                                     quoted(dir / "log.csv"));
  ASSERT_EQ(csv.status, 1) << csv.err;
  const Result again =
      run_hapticboard("run --stylus replay:" + quoted(dir / "log.h5") +
                      " --trials 1 --max-time 2 --log " + quoted(dir / "again.csv"));
  EXPECT_EQ(again.status, 1) << again.err;
  EXPECT_EQ(read_file(dir / "again.csv"), read_file(dir / "log.csv"));
  fs::remove_all(dir);
}

// the python3 that has h5py: PATH's, else Debian's own (a pyenv python3 on
// PATH may lack Debian's python3-h5py)
std::string python_with_h5py() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(py) + " -c 'import h5py' > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return py;
  }
  return "";
}

// h5py reads every column of the .h5 (or .delta.h5) at `h5` as the .csv
// holds it, each dataset through the pipeline `filters` (HDF5's ids, in
// order); `env` is put before the command (HDF5_PLUGIN_PATH=...). What the
// script printed: "ok ROWS DATASETS"
std::string check_with_h5py(const std::string& py, const fs::path& dir, const char* h5,
                            const char* filters, const std::string& env) {
  const fs::path script = dir / "check.py";
  write_file(script, R"(import csv, math, sys, h5py
path_h5, path_csv, filters = sys.argv[1], sys.argv[2], [int(x) for x in sys.argv[3].split(',')]
with open(path_csv) as f:
    rows = list(csv.reader(line for line in f if not line.startswith('#')))
header, rows = rows[0], rows[1:]
with h5py.File(path_h5, 'r') as f:
    assert f.attrs['columns'].split(',') == header, 'columns attribute'
    assert f.attrs['condition'] == 'VHC' and f.attrs['seed'] == 7, dict(f.attrs)
    assert f.attrs['game'] == 'modified' and len(f.attrs['level_hash']) == 16
    assert f['t'].attrs['unit'] == 's' and f['f_hip_x'].attrs['unit'] == 'N'
    assert f['k_hn_x'].attrs['unit'] == 'N/u' and f['trial'].attrs['unit'] == ''
    assert 'run_ended' not in f.attrs
    fields = list(zip(*rows))
    unit = {name: f[name].attrs['unit'] for name in header}
    address = {name: h5py.h5o.get_info(f[name].id).addr for name in header}
    own = []
    for i, name in enumerate(header):
        d = f[name]
        assert d.dtype == 'float64' and d.shape == (len(rows),), name
        assert d.compression == 'gzip' and d.shuffle and d.chunks is not None, name
        plist = d.id.get_create_plist()
        pipeline = [plist.get_filter(k)[0] for k in range(plist.get_nfilters())]
        assert pipeline == filters, (name, pipeline)
        # a second name of the first earlier column with its own dataset, the
        # same unit and the same values (equal fields: the same double)
        same = [j for j in own if unit[header[j]] == unit[name] and fields[j] == fields[i]]
        if same:
            assert address[name] == address[header[same[0]]], (name, header[same[0]])
        else:
            assert address[name] not in [address[header[j]] for j in own], name
            own.append(i)
        values = d[:]
        for r, v in zip(rows, values):
            field = r[i]
            if field == '':
                assert math.isnan(v), (name, v)
            else:
                assert float(field) == v, (name, field, v)
# the modified game's one role machine and the cue: stored once
assert address['f_out_y'] == address['cue_y'] and address['role_z'] == address['role_x']
assert address['tau_l_z'] == address['tau_l_x'] and address['f_out_x'] != address['f_hip_x']
print('ok', len(rows), len(own))
)");
  const fs::path out = dir / "out.txt";
  const std::string cmd = env + " " + py + " " + quoted(script) + " " + quoted(dir / h5) + " " +
                          quoted(dir / "log.csv") + " " + filters + " > " + quoted(out) + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << read_file(out);
  return read_file(out);
}

TEST(LogFormats, H5pyReadsTheH5AsTheCsvReads) {
  const std::string py = python_with_h5py();
  if (py.empty())
    GTEST_SKIP() << "python3 has no h5py (Debian: python3-h5py, scripts/install-deps)";
  const auto dir = fresh_dir("log_formats_h5py");
  record_every_format(dir);
  // 39 datasets for 49 columns: the modified game's one role machine and
  // the cue (8 second names), and collected and faults, 0 like target in
  // these 12 s; the shuffle (2), then deflate (1): no plugin needed
  EXPECT_EQ(check_with_h5py(py, dir, "log.h5", "2,1", "HDF5_PLUGIN_PATH=/nonexistent"),
            "ok 12000 39\n");
  fs::remove_all(dir);
}

TEST(LogFormats, H5pyReadsTheDeltaH5WithItsPluginAsTheCsvReads) {
  const std::string py = python_with_h5py();
  if (py.empty())
    GTEST_SKIP() << "python3 has no h5py (Debian: python3-h5py, scripts/install-deps)";
  const auto dir = fresh_dir("log_formats_h5py_delta");
  record_every_format(dir);
  // the delta (305) first, with the build's plugin
  EXPECT_EQ(check_with_h5py(py, dir, "log.delta.h5", "305,2,1",
                            "HDF5_PLUGIN_PATH=" + quoted(HB_H5_PLUGIN_DIR)),
            "ok 12000 39\n");
  // without it, h5py lists the columns but cannot read one
  write_file(dir / "without.py", R"(import sys, h5py
with h5py.File(sys.argv[1], 'r') as f:
    assert 'hip_x' in f and f['hip_x'].shape == (12000,)
    try:
        f['hip_x'][:]
        print('read')
    except OSError:
        print('refused')
)");
  const std::string cmd = "HDF5_PLUGIN_PATH=" + quoted(dir / "no_plugins") + " " + py + " " +
                          quoted(dir / "without.py") + " " + quoted(dir / "log.delta.h5") + " > " +
                          quoted(dir / "without.txt") + " 2>&1";
  fs::create_directory(dir / "no_plugins");
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "without.txt");
  EXPECT_EQ(read_file(dir / "without.txt"), "refused\n");
  fs::remove_all(dir);
}

TEST(LogFormats, AnotherExtensionIsRefused) {
  const auto dir = fresh_dir("log_formats_extension");
  for (const char* name : {"log.txt", "log.zst", "log.hdf5", "log", "log.delta"}) {
    const Result r = run_hapticboard(std::string(kRun) + "--log " + quoted(dir / name));
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find((dir / name).string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--log"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".csv, .csv.zst, .h5 or .delta.h5"), std::string::npos) << r.err;
  }
  EXPECT_EQ(entries_in(dir), 0u);
  fs::remove_all(dir);
}

void cut_to_half(const fs::path& p) {
  fs::resize_file(p, fs::file_size(p) / 2);
}

// bytes of the file overwritten from its middle on
void scribble(const fs::path& p) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(fs::file_size(p) / 2));
  const std::string junk(4096, '\x5a');
  f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
}

TEST(LogFormats, ABrokenZstOrH5IsRefusedNamingTheFile) {
  const auto dir = fresh_dir("log_formats_broken");
  record_every_format(dir);
  fs::copy_file(dir / "log.csv.zst", dir / "cut.csv.zst");
  cut_to_half(dir / "cut.csv.zst");
  fs::copy_file(dir / "log.h5", dir / "cut.h5");
  cut_to_half(dir / "cut.h5");
  fs::copy_file(dir / "log.h5", dir / "scribbled.h5");
  scribble(dir / "scribbled.h5");
  fs::copy_file(dir / "log.delta.h5", dir / "cut.delta.h5");
  cut_to_half(dir / "cut.delta.h5");
  fs::copy_file(dir / "log.delta.h5", dir / "scribbled.delta.h5");
  scribble(dir / "scribbled.delta.h5");
  fs::copy_file(dir / "log.csv", dir / "text.h5");
  fs::copy_file(dir / "log.csv", dir / "text.csv.zst");
  for (const char* name : {"cut.csv.zst", "cut.h5", "scribbled.h5", "cut.delta.h5",
                           "scribbled.delta.h5", "text.h5", "text.csv.zst"}) {
    const Result render = run_hapticboard("render " + quoted(dir / name) + " --events " +
                                          quoted(dir / "log.csv.jsonl") +
                                          " --size 64x48 --frames " + quoted(dir / "frames"));
    EXPECT_EQ(render.status, 2) << name << ": " << render.err;
    EXPECT_NE(render.err.find((dir / name).string()), std::string::npos) << render.err;
    const Result replay =
        run_hapticboard("run --stylus replay:" + quoted(dir / name) + " --duration 1");
    EXPECT_EQ(replay.status, 2) << name << ": " << replay.err;
    EXPECT_NE(replay.err.find((dir / name).string()), std::string::npos) << replay.err;
    EXPECT_FALSE(fs::exists(dir / "frames")) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
