#include "game/assets_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "game/input_error.h"

namespace hb::game {
namespace {

namespace fs = std::filesystem;

// `path` is `dir` or lies under it (both made canonical as far as they exist)
bool is_under(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) return false;
  const fs::path rel = p.lexically_relative(d);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::string assets_dir() {
  const char* env = std::getenv("HAPTICBOARD_ASSETS");
  if (env != nullptr && *env != '\0') return env;

  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return HB_DEFAULT_ASSETS_DIR;
  const fs::path installed = (exe.parent_path() / HB_ASSETS_FROM_BINDIR).lexically_normal();
  if (fs::is_directory(installed, ec)) return installed.string();
  if (is_under(exe, HB_BUILD_DIR)) return HB_DEFAULT_ASSETS_DIR;
  throw InputError(installed.string(), 0, "",
                   "assets folder not found (looked for it beside " + exe.string() +
                       "); install with cmake --install, or set HAPTICBOARD_ASSETS to the assets "
                       "folder");
}

}  // namespace hb::game
