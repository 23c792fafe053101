#include "game/app/experiment_study.h"

#include <cstdio>

#include "haptics/splitmix64.h"

namespace hb::game::app {

std::uint64_t subject_seed(std::uint64_t study_seed, int subject) {
  std::uint64_t state =
      study_seed ^ (std::uint64_t{0x7375626a65637400} + static_cast<std::uint64_t>(subject));
  return haptics::splitmix64_next(state);
}

std::uint64_t block_play_seed(std::uint64_t subject_seed, std::size_t block) {
  std::uint64_t state = subject_seed ^ (std::uint64_t{0x626c6f636b00} + block);
  return haptics::splitmix64_next(state);
}

std::string subject_folder(int subject) {
  char name[16];
  std::snprintf(name, sizeof name, "s%03d", subject);
  return name;
}

std::string block_file_name(std::size_t block_index, const Block& block, int part) {
  char name[64];
  if (part <= 1) {
    std::snprintf(name, sizeof name, "b%02zu_%s_%s", block_index + 1, to_string(block.phase),
                  to_string(block.condition));
  } else {
    std::snprintf(name, sizeof name, "b%02zu_%s_%s.p%d", block_index + 1, to_string(block.phase),
                  to_string(block.condition), part);
  }
  return name;
}

}  // namespace hb::game::app
