#include "game/app/output_paths.h"

#include <sys/stat.h>

#include <filesystem>
#include <system_error>

#include "game/input_error.h"

namespace hb::game::app {
namespace {

namespace fs = std::filesystem;

// what identifies a path: its inode when it exists, and its normalised name
struct Identity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  fs::path name;
};

Identity identity_of(const std::string& path) {
  Identity id;
  std::error_code ec;
  id.name = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) id.name = fs::absolute(path).lexically_normal();
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
  }
  return id;
}

bool same(const Identity& a, const Identity& b) {
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  return a.name == b.name;
}

// whether `inner` lies inside the folder `outer`
bool inside(const Identity& inner, const Identity& outer) {
  const auto [end, unused] =
      std::mismatch(outer.name.begin(), outer.name.end(), inner.name.begin(), inner.name.end());
  return end == outer.name.end() && inner.name != outer.name;
}

std::string described(const NamedPath& p) {
  return p.option + " " + quote(p.path);
}

void check_kind(const NamedPath& out) {
  std::error_code ec;
  const fs::file_status st = fs::status(out.path, ec);
  if (out.kind == PathKind::kFile && fs::is_directory(st)) {
    throw InputError(out.path, 0, out.option, "is an existing folder; give a file name");
  }
  if (out.kind == PathKind::kFolder && fs::exists(st) && !fs::is_directory(st)) {
    throw InputError(out.path, 0, out.option, "is an existing file; give a folder");
  }
}

// an output clashes with a path that is the same file, or that lies
// inside it when the output is a folder of frames
void check_pair(const NamedPath& out, const Identity& out_id, const NamedPath& other,
                const Identity& other_id, const char* other_role) {
  const bool in_folder = out.kind == PathKind::kFolder && inside(other_id, out_id);
  if (!same(out_id, other_id) && !in_folder) return;
  throw InputError(out.path, 0, out.option,
                   std::string(in_folder ? "the folder would hold " : "is the same file as ") +
                       other_role + " " + described(other));
}

}  // namespace

void check_output_paths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs) {
  std::vector<Identity> in_ids, out_ids;
  for (const NamedPath& p : inputs) in_ids.push_back(identity_of(p.path));
  for (const NamedPath& p : outputs) out_ids.push_back(identity_of(p.path));
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    check_kind(outputs[o]);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      check_pair(outputs[o], out_ids[o], inputs[i], in_ids[i], "the input");
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      if (k == o) continue;
      check_pair(outputs[o], out_ids[o], outputs[k], out_ids[k], "the output");
    }
  }
}

void create_parent_folders(const NamedPath& output) {
  const fs::path parent = fs::path(output.path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) {
    throw InputError(output.path, 0, output.option,
                     "cannot create its folder " + quote(parent.string()) + ": " + ec.message());
  }
}

}  // namespace hb::game::app
