#pragma once
// `hapticboard merge --out DIR SHARD_DIR...`: joins the folders of a study
// played in shards (`experiment --shard I/N`) into the folder the unsharded
// study would have written: its manifest, its participants' folders, and one
// trials.csv in subject order, the same bytes (docs/cluster.md).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hb::game::app {

struct MergeOptions {
  std::string out_dir;
  std::vector<std::string> shards;
};

void add_merge_options(CLI::App& app, MergeOptions& o);

// throws InputError when the shards are not the N parts of one study
int do_merge(const MergeOptions& o);

}  // namespace hb::game::app
