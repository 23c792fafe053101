#include "game/app/cli.h"

int main(int argc, char** argv) {
  return hb::game::app::run_cli(argc, argv);
}
