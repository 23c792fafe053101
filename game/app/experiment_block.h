#pragma once
// One block of a participant's schedule played and kept: its run of the
// servo, its events and summary, and its rows of trials.csv
// (docs/experiments.md). In simulated time a block is played whole, and an
// interrupted one is played again from its start (it gives the same bytes).
// In real time every trial is kept on the disk as it ends (a trial journal),
// and a block cut off by an interrupt, a crash or a power cut is played on
// from its first unfinished trial, as a new part of the block.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "game/app/batch_runner.h"
#include "game/app/experiment_rows.h"
#include "game/app/experiment_study.h"
#include "game/player/simulated_player.h"
#include "haptics/force_statistics.h"

namespace hb::game::app {

struct BlockRun {
  const Study& study;
  const ParticipantPlan& plan;
  std::size_t index = 0;
  std::filesystem::path folder;
  // real time: the wall-clock length of the break the operator gave before
  // the block (< 0: none was taken in this sitting)
  double break_taken_s = -1.0;
};

struct BlockResult {
  std::vector<Row> rows;  // the block's rows of trials.csv
  // kTrials once every trial of the block is played
  RunEnd end = RunEnd::kTrials;
  double played_s = 0.0;  // the seconds of play of this sitting
  // the practice block's force statistics (they seed RE and VHC)
  std::optional<haptics::ForceCalibration> practice;
  // the trials of the block still to play when it ended early
  int trials_left = 0;
  // what the simulated participant had learnt by the block's end (none for a
  // person at a device)
  std::optional<player::Learnt> learnt;
};

// the result of a block played whole before (its rows file); none otherwise.
// Throws InputError on a rows file this program did not write
std::optional<BlockResult> saved_block(const BlockRun& b);

// the trials of the block still to play (all of them in simulated time,
// where an unfinished block is played again whole)
int trials_left(const BlockRun& b);

// what a block carries from the ones before it
struct BlockCarry {
  // the practice game's statistics, for a block they seed
  const haptics::ForceCalibration* practice = nullptr;
  // what the simulated participant learnt in the block before (none: it
  // starts from its subject's priors)
  const player::Learnt* learnt = nullptr;
};

// plays the block, or what is left of it; saves its rows once it is done
BlockResult play_block(const BlockRun& b, const BlockCarry& carry);

}  // namespace hb::game::app
