#pragma once
// Reading a stylus script (CSV) for the scripted stylus. Format:
// docs/stylus-scripts.md. Header `t,x,z` (position mode, board units) or
// `t,fx,fz` (force mode, N); rows in strictly increasing t (s).

#include <string>

#include "haptics/scripted_stylus.h"

namespace hb::game::app {

// throws InputError naming the file, line and field of the first problem
haptics::StylusScript load_stylus_script(const std::string& path);

// the same, from text already read (`path` names it in errors)
haptics::StylusScript parse_stylus_script(const std::string& text, const std::string& path);

}  // namespace hb::game::app
