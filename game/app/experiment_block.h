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
};

// the result of a block played whole before (its rows file); none otherwise.
// Throws InputError on a rows file this program did not write
std::optional<BlockResult> saved_block(const BlockRun& b);

// the trials of the block still to play (all of them in simulated time,
// where an unfinished block is played again whole)
int trials_left(const BlockRun& b);

// plays the block, or what is left of it; saves its rows once it is done.
// `practice`: the practice game's statistics for a block they seed
BlockResult play_block(const BlockRun& b, const haptics::ForceCalibration* practice);

}  // namespace hb::game::app
