#pragma once
// One study of `hapticboard experiment` as its options set it, and what
// follows from it alone: each participant's seed, each block's seed, the
// names of the participants' folders and block files (docs/experiments.md).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "game/app/experiment_design.h"
#include "game/player/personas.h"

namespace hb::game::app {

// the trials whose blocks get a log or a video (--log-trials, --video-trials):
// `all`, a phase (`practice`, `evaluation`, `post`), a condition (`EC`), or a
// condition's trial (`EC:5`), comma-separated; empty: none
struct TrialSelection {
  std::vector<std::string> items;
  bool any() const noexcept { return !items.empty(); }
  // whether one of the block's trials (`first`.. `first + count - 1`) is chosen
  bool chooses(const Block& block) const;
};

// throws InputError naming `option`
TrialSelection parse_trial_selection(const std::string& text, const char* option);

struct Study {
  Design design = Design::kExp2;
  int subjects = 1;
  std::uint64_t seed = 1;
  int jobs = 1;
  player::Persona persona = player::Persona::kPopulation;
  std::filesystem::path dir;
  bool resume = false;
  // this run plays the participants i with (i - 1) mod count == index - 1
  int shard_index = 1;
  int shard_count = 1;
  // simulated, or udp:PORT (a person at a device); --realtime plays in
  // wall-clock time with an operator at the terminal
  std::string stylus = "simulated";
  bool realtime = false;
  std::string bind = "127.0.0.1";
  // the study's own level and config (default: the design's game's level)
  std::string level_path;
  std::string config_path;
  // the blocks that get a log (in `log_extension`'s format) or a video
  TrialSelection log_trials;
  TrialSelection video_trials;
  std::string log_extension = ".h5";
};

inline bool simulated(const Study& s) {
  return s.stylus == "simulated";
}

// one seed per participant, drawn from the study's seed: participants differ,
// and a participant's draw does not depend on how many others there are
std::uint64_t subject_seed(std::uint64_t study_seed, int subject);

// another stream for each block: the participant's motor noise and choices
// are new in every block, the participant's parameters stay
std::uint64_t block_play_seed(std::uint64_t play_seed, std::size_t block);

// sNNN
std::string subject_folder(int subject);

// bKK_PHASE_COND, and bKK_PHASE_COND.pP for the P-th part (P >= 2) of a
// block played on after an interrupt (real time only)
std::string block_file_name(std::size_t block_index, const Block& block, int part);

}  // namespace hb::game::app
