#include "game/app/experiment_study.h"

#include <algorithm>
#include <cstdio>

#include "game/input_error.h"
#include "haptics/splitmix64.h"

namespace hb::game::app {
namespace {

bool is_phase(const std::string& s) {
  return s == "practice" || s == "evaluation" || s == "post";
}

bool is_condition(const std::string& s) {
  return s == "NG" || s == "EC" || s == "RE" || s == "VHC";
}

// COND:N, N a whole number from 1
bool is_condition_trial(const std::string& s) {
  const std::size_t colon = s.find(':');
  if (colon == std::string::npos || !is_condition(s.substr(0, colon))) return false;
  const std::string n = s.substr(colon + 1);
  return !n.empty() && n.size() <= 4 && n.find_first_not_of("0123456789") == std::string::npos &&
         std::stoi(n) >= 1;
}

bool chooses_item(const std::string& item, const Block& k) {
  if (item == "all") return true;
  if (is_phase(item)) return item == to_string(k.phase);
  const std::size_t colon = item.find(':');
  if (item.substr(0, colon) != to_string(k.condition)) return false;
  if (colon == std::string::npos) return true;
  const int n = std::stoi(item.substr(colon + 1));
  return n >= k.first_trial && n < k.first_trial + k.trials;
}

}  // namespace

bool TrialSelection::chooses(const Block& block) const {
  for (const std::string& item : items) {
    if (chooses_item(item, block)) return true;
  }
  return false;
}

TrialSelection parse_trial_selection(const std::string& text, const char* option) {
  TrialSelection sel;
  std::size_t begin = 0;
  while (begin <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    if (item != "all" && !is_phase(item) && !is_condition(item) && !is_condition_trial(item)) {
      throw InputError("", 0, option,
                       "expected all, practice, evaluation, post, a condition (NG, EC, RE, VHC) "
                       "or CONDITION:TRIAL, comma-separated, got " +
                           quote(item));
    }
    sel.items.push_back(item);
    begin = comma + 1;
  }
  return sel;
}

std::uint64_t subject_seed(std::uint64_t study_seed, int subject) {
  // the study's seed is mixed before the subject is added: with the seed
  // XORed into constant + subject, study seeds 1 and 2 shared subjects
  // (seed 2's subject 6 was seed 1's subject 5)
  std::uint64_t mixed = study_seed;
  std::uint64_t state = haptics::splitmix64_next(mixed) + std::uint64_t{0x7375626a65637400} +
                        static_cast<std::uint64_t>(subject);
  return haptics::splitmix64_next(state);
}

std::uint64_t block_play_seed(std::uint64_t play_seed, std::size_t block) {
  std::uint64_t state = play_seed ^ (std::uint64_t{0x626c6f636b00} + block);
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
