#pragma once
// Before anything runs: no output may be an input, or another output, and
// every output must be of the kind it will be written as (a file or a
// folder). Outputs are compared with inputs and with each other by file
// identity (device and inode, so hard links, symbolic links and `..` are
// seen through) and by name (the absolute, normalised path, for outputs
// that do not exist yet). A clash is bad input naming both (exit 2).

#include <string>
#include <vector>

namespace hb::game::app {

enum class PathKind { kFile, kFolder };

struct NamedPath {
  std::string option;  // how the user gave it: "--log", "--stylus scripted:", "scenario file"
  std::string path;
  PathKind kind = PathKind::kFile;
};

// throws InputError naming both paths on a clash, or the output when it
// is an existing folder where a file is written (or a file where a folder)
void check_output_paths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs);

// creates the missing parent folders of an output file; throws InputError
void create_parent_folders(const NamedPath& output);

}  // namespace hb::game::app
