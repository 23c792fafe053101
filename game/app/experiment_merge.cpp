#include "game/app/experiment_merge.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "game/app/atomic_file.h"
#include "game/app/exit_status.h"
#include "game/app/option_values.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Shard {
  fs::path dir;
  int index = 0;
  int count = 0;
  json study;  // the manifest without its "shard"
  std::string csv;
};

Shard read_shard(const std::string& dir) {
  Shard s;
  s.dir = dir;
  const fs::path manifest = s.dir / "manifest.json";
  if (!fs::exists(manifest)) throw InputError(manifest.string(), 0, "manifest", "no study here");
  s.study = json::parse(read_text_file(manifest.string()), nullptr, false);
  if (s.study.is_discarded() || !s.study.is_object() || !s.study.contains("shard") ||
      !s.study["shard"].is_string()) {
    throw InputError(manifest.string(), 0, "shard", "not the manifest of a shard (--shard I/N)");
  }
  const std::string text = s.study["shard"].get<std::string>();
  s.study.erase("shard");
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError(manifest.string(), 0, "shard", "expected I/N");
  s.count = static_cast<int>(parse_whole(text.substr(slash + 1), "shard", 1, 9999));
  s.index = static_cast<int>(parse_whole(text.substr(0, slash), "shard", 1, s.count));
  const fs::path csv = s.dir / "trials.csv";
  if (!fs::exists(csv)) {
    throw InputError(csv.string(), 0, "trials.csv", "the shard is not finished (--resume it)");
  }
  s.csv = read_text_file(csv.string());
  return s;
}

// the shards are parts 1..N of one study, each given once
void check_parts(const std::vector<Shard>& shards) {
  std::set<int> seen;
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    const std::string where = (s.dir / "manifest.json").string();
    if (s.study != first.study) throw InputError(where, 0, "manifest", "another study's shard");
    if (s.count != static_cast<int>(shards.size())) {
      throw InputError(where, 0, "shard",
                       "a part of " + std::to_string(s.count) + ", but " +
                           std::to_string(shards.size()) + " shards were given");
    }
    if (!seen.insert(s.index).second) {
      throw InputError(where, 0, "shard", "part " + std::to_string(s.index) + " given twice");
    }
  }
}

// the rows of every shard, in subject order; the header is the first line
std::string merged_csv(const std::vector<Shard>& shards) {
  std::string header;
  std::vector<std::pair<int, std::string>> rows;
  for (const Shard& s : shards) {
    if (s.csv.empty()) continue;  // a shard with no participant
    std::size_t at = s.csv.find('\n') + 1;
    const std::string h = s.csv.substr(0, at);
    if (!header.empty() && h != header) {
      throw InputError((s.dir / "trials.csv").string(), 1, "header", "other columns");
    }
    header = h;
    while (at < s.csv.size()) {
      const std::size_t end = s.csv.find('\n', at);
      const std::string line = s.csv.substr(at, end - at + 1);
      rows.emplace_back(std::stoi(line.substr(0, line.find(','))), line);
      at = end + 1;
    }
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out = header;
  for (const auto& r : rows) out += r.second;
  return out;
}

void copy_participants(const std::vector<Shard>& shards, const fs::path& out) {
  for (const Shard& s : shards) {
    for (const auto& e : fs::directory_iterator(s.dir)) {
      if (!e.is_directory()) continue;
      fs::copy(e.path(), out / e.path().filename(), fs::copy_options::recursive);
    }
  }
}

}  // namespace

void add_merge_options(CLI::App& app, MergeOptions& o) {
  app.add_option("--out", o.out_dir, "the merged study's folder (new or empty)")->required();
  app.add_option("shards", o.shards, "the shards' folders (experiment --shard I/N)")->required();
}

int do_merge(const MergeOptions& o) {
  std::vector<Shard> shards;
  for (const std::string& d : o.shards) shards.push_back(read_shard(d));
  check_parts(shards);
  const fs::path out = o.out_dir;
  if (fs::exists(out) && (!fs::is_directory(out) || !fs::is_empty(out))) {
    throw InputError(out.string(), 0, "--out", "give a new or empty folder");
  }
  const std::string csv = merged_csv(shards);
  fs::create_directories(out);
  copy_participants(shards, out);
  AtomicFile manifest((out / "manifest.json").string());
  manifest.write(shards.front().study.dump(2) + "\n");
  manifest.commit();
  AtomicFile trials((out / "trials.csv").string());
  trials.write(csv);
  trials.commit();
  std::printf("%zu shards merged: %s\n", shards.size(), (out / "trials.csv").string().c_str());
  return kExitOk;
}

}  // namespace hb::game::app
