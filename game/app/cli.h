#pragma once
// The command line of build/hapticboard: subcommands, options, exit status
// (0 success, 1 failure at run time, 2 bad input).

namespace hb::game::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;

int run_cli(int argc, char** argv);

}  // namespace hb::game::app
