#pragma once
// Where the program finds its assets (levels, meshes, scripts): README.md
// "Install".

#include <string>

namespace hb::game {

// the assets folder, first of:
//  1. $HAPTICBOARD_ASSETS, when set and not empty (taken as it is);
//  2. the installed layout beside the running program (/proc/self/exe):
//     <bindir>/../share/hapticboard/assets (HB_ASSETS_FROM_BINDIR, from
//     GNUInstallDirs), when that folder exists;
//  3. the source tree's assets/ (HB_DEFAULT_ASSETS_DIR), only for a program
//     inside its build folder (the build tree's binary and the tests), or
//     when /proc/self/exe cannot be read.
// Otherwise (an installed program whose share/ is missing) it throws an
// InputError naming the folder it looked for, so the run exits with 2.
std::string assets_dir();

}  // namespace hb::game
