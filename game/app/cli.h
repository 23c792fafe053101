#pragma once
// The command line of build/hapticboard: its subcommands and options; the
// exit status is game/app/exit_status.h's.

#include "game/app/exit_status.h"

namespace hb::game::app {

int run_cli(int argc, char** argv);

}  // namespace hb::game::app
