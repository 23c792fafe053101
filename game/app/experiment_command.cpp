#include "game/app/experiment_command.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "game/app/atomic_file.h"
#include "game/app/batch_runner.h"
#include "game/app/event_log.h"
#include "game/app/exit_status.h"
#include "game/app/experiment_design.h"
#include "game/app/experiment_rows.h"
#include "game/app/interrupt.h"
#include "game/app/option_values.h"
#include "game/app/recorded_run.h"
#include "game/app/run_setup.h"
#include "game/app/summary.h"
#include "game/input_error.h"
#include "game/player/personas.h"
#include "game/player/simulated_player.h"
#include "game/text_file.h"
#include "render/progress_bar.h"

namespace hb::game::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// the most participants of one study folder (a 1000-participant study is the
// issue's largest; ten times that fits the 3-digit folders poorly, so 9999)
constexpr int kMaxSubjects = 9999;
constexpr int kMaxJobs = 256;
// a block that has not finished its trials after this long has failed
// (a 5-game block takes about 5 minutes, thesis L308)
constexpr double kBlockMaxTime_s = 1800.0;

struct Study {
  Design design = Design::kExp2;
  int subjects = 1;
  std::uint64_t seed = 1;
  int jobs = 1;
  player::Persona persona = player::Persona::kNovice;
  fs::path dir;
  bool resume = false;
  // this run plays the participants i with (i - 1) mod count == index - 1
  int shard_index = 1;
  int shard_count = 1;
};

bool in_shard(const Study& s, int subject) {
  return (subject - 1) % s.shard_count == s.shard_index - 1;
}

int subjects_in_shard(const Study& s) {
  int n = 0;
  for (int i = 1; i <= s.subjects; ++i) n += in_shard(s, i) ? 1 : 0;
  return n;
}

// --shard I/N, 1 <= I <= N
void parse_shard(const std::string& text, Study& s) {
  if (text.empty()) return;
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw InputError("", 0, "--shard", "expected I/N (the I-th of N parts), got " + quote(text));
  }
  s.shard_count = static_cast<int>(parse_whole(text.substr(slash + 1), "--shard", 1, kMaxSubjects));
  s.shard_index = static_cast<int>(parse_whole(text.substr(0, slash), "--shard", 1, s.shard_count));
}

Study parse_study(const ExperimentOptions& o) {
  Study s;
  const auto design = parse_design(o.design);
  if (!design) throw InputError("", 0, "--design", "expected exp1 or exp2, got " + quote(o.design));
  s.design = *design;
  s.subjects = static_cast<int>(parse_whole(o.subjects, "--subjects", 1, kMaxSubjects));
  s.seed = parse_seed(o.seed, "--seed");
  s.jobs = static_cast<int>(parse_whole(o.jobs, "--jobs", 1, kMaxJobs));
  s.persona = persona_option(o.persona);
  if (o.out_dir.empty()) throw InputError("", 0, "--out", "give the study's folder");
  s.dir = o.out_dir;
  s.resume = o.resume;
  parse_shard(o.shard, s);
  return s;
}

// one seed per participant, drawn from the study's seed: participants differ,
// and a participant's draw does not depend on how many others there are
std::uint64_t subject_seed(std::uint64_t seed, int subject) {
  std::uint64_t state =
      seed ^ (std::uint64_t{0x7375626a65637400} + static_cast<std::uint64_t>(subject));
  return haptics::splitmix64_next(state);
}

// another stream for each block: the participant's motor noise and choices
// are new in every block, the participant's parameters stay
std::uint64_t block_play_seed(std::uint64_t subject, std::size_t block) {
  std::uint64_t state = subject ^ (std::uint64_t{0x626c6f636b00} + block);
  return haptics::splitmix64_next(state);
}

json participant_json(const Study& s, const ParticipantPlan& plan) {
  const std::uint64_t seed = subject_seed(s.seed, plan.subject);
  return {{"subject", plan.subject},
          {"seed", seed},
          {"order", plan.order_label},
          {"blocks", plan.blocks.size()},
          {"player", player_params_json(player::draw_subject(s.persona, seed))}};
}

json manifest_json(const Study& s) {
  json m = {{"program", "hapticboard"},      {"version", HB_VERSION},
            {"design", to_string(s.design)}, {"seed", s.seed},
            {"subjects", s.subjects},        {"persona", player::to_string(s.persona)},
            {"stylus", "simulated"}};
  // a shard says which part it is; hapticboard merge takes it out again
  if (s.shard_count > 1)
    m["shard"] = std::to_string(s.shard_index) + "/" + std::to_string(s.shard_count);
  m["participants"] = json::array();
  for (int i = 1; i <= s.subjects; ++i) {
    m["participants"].push_back(participant_json(s, plan_participant(s.design, i)));
  }
  return m;
}

// a new study writes its manifest; a resumed one must be the same study
void open_study(const Study& s) {
  const fs::path manifest = s.dir / "manifest.json";
  const json m = manifest_json(s);
  if (s.resume) {
    if (!fs::exists(manifest)) {
      throw InputError(manifest.string(), 0, "--resume", "no study to resume in this folder");
    }
    const json old = json::parse(read_text_file(manifest.string()), nullptr, false);
    if (old.is_discarded() || old != m) {
      throw InputError(manifest.string(), 0, "--resume",
                       "the folder holds another study (design, seed, subjects, persona or "
                       "program version differ)");
    }
    return;
  }
  if (fs::exists(s.dir) && !fs::is_directory(s.dir)) {
    throw InputError(s.dir.string(), 0, "--out", "is an existing file; give a folder");
  }
  if (fs::exists(s.dir) && !fs::is_empty(s.dir)) {
    throw InputError(s.dir.string(), 0, "--out",
                     "the folder is not empty: give a new one, or --resume");
  }
  fs::create_directories(s.dir);
  AtomicFile f(manifest.string());
  f.write(m.dump(2) + "\n");
  f.commit();
}

struct BlockRun {
  const Study& study;
  const ParticipantPlan& plan;
  std::size_t index;
  fs::path folder;
};

std::string block_name(const BlockRun& b) {
  const Block& k = b.plan.blocks[b.index];
  char name[64];
  std::snprintf(name, sizeof name, "b%02zu_%s_%s", b.index + 1, to_string(k.phase),
                to_string(k.condition));
  return name;
}

RunChoices block_choices(const BlockRun& b) {
  const Block& k = b.plan.blocks[b.index];
  RunChoices c;
  c.game = b.study.design == Design::kExp1 ? GameVersion::kOriginal : GameVersion::kModified;
  c.stylus = "simulated";
  c.persona = player::to_string(b.study.persona);
  c.seed = subject_seed(b.study.seed, b.plan.subject);
  c.trials = k.trials;
  c.condition = to_string(k.condition);
  c.first_order = k.first_order;
  return c;
}

// the participant, with the block's own stream of noise and choices
std::unique_ptr<player::SimulatedPlayer> block_player(const BlockRun& b, const RunSetup& setup) {
  const ModelParams& m = setup.params.model;
  const std::uint64_t seed = subject_seed(b.study.seed, b.plan.subject);
  player::PlayerParams p = player::draw_subject(b.study.persona, seed);
  p.play_seed = block_play_seed(seed, b.index);
  return std::make_unique<player::SimulatedPlayer>(p, m.hand.m_per_u, m.negotiation.dt_s,
                                                   m.board.ball_start_u);
}

// the run's record, and where the block stands in the study
json block_record(const BlockRun& b, const RunChoices& c, const RunSetup& setup) {
  const Block& k = b.plan.blocks[b.index];
  json r = run_record(c, setup);
  r["experiment"] = {{"design", to_string(b.study.design)},
                     {"subject", b.plan.subject},
                     {"block", b.index + 1},
                     {"phase", to_string(k.phase)},
                     {"first_trial", k.first_trial},
                     {"first_order", k.first_order},
                     {"break_before_s", k.break_before_s},
                     {"break_reason", k.break_reason}};
  return r;
}

struct BlockOutcome {
  RunStats stats;
  json summary;
};

// plays one block: its run, its events and summary in the participant's folder
BlockOutcome play_block(const BlockRun& b, const haptics::ForceCalibration* practice,
                        haptics::ForceCalibration* collect) {
  const Block& k = b.plan.blocks[b.index];
  const RunChoices c = block_choices(b);
  const RunSetup setup = make_run_setup(c);
  const auto player = block_player(b, setup);
  ServoState state(setup.params);
  // the practice game's statistics set the thresholds, by the rule a
  // practice game inside a run uses (haptics::apply_calibration)
  if (k.seeded_by_practice && practice != nullptr)
    haptics::apply_calibration(setup.params.condition.roles, state.roles, *practice);
  const std::string base = (b.folder / block_name(b)).string();
  EventLog events(base + ".events.jsonl");
  events.write(block_record(b, c, setup));
  RunOutputs outputs;
  outputs.events = &events;
  outputs.force_statistics = collect;
  const double dt = setup.params.model.negotiation.dt_s;
  const RunLimits limits{ticks_in(kBlockMaxTime_s * k.trials, dt, "block"), true};
  BlockOutcome out;
  out.stats = run_batch(setup.params, state, {player.get(), player.get()}, limits, outputs);
  events.commit();
  out.summary = summary_json(c, setup, out.stats);
  AtomicFile summary(base + ".summary.json");
  write_summary(summary, out.summary);
  return out;
}

struct ParticipantResult {
  std::vector<Row> rows;
  bool interrupted = false;
  int failed_blocks = 0;
  double simulated_s = 0.0;
};

// a block already played (a resumed study) leaves its rows file
struct SavedBlock {
  std::vector<Row> rows;
  std::optional<haptics::ForceCalibration> practice;
};

std::optional<SavedBlock> load_saved(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  // ordered: the rows keep their columns' order
  const Row j = Row::parse(read_text_file(path.string()), nullptr, false);
  if (j.is_discarded() || !j.contains("rows") || !j["rows"].is_array()) {
    throw InputError(path.string(), 0, "rows", "not a block this program wrote");
  }
  SavedBlock saved;
  for (const Row& r : j["rows"]) saved.rows.push_back(r);
  if (j.contains("practice"))
    saved.practice = calibration_from_json(json(j["practice"]), path.string());
  return saved;
}

void save_block(const fs::path& path, const std::vector<Row>& rows, const RunStats& stats,
                const haptics::ForceCalibration* practice) {
  nlohmann::ordered_json j;
  j["ended"] = to_string(stats.end);
  j["rows"] = rows;
  if (practice != nullptr) j["practice"] = calibration_json(*practice);
  AtomicFile f(path.string());
  f.write(j.dump(1) + "\n");
  f.commit();
}

std::string subject_folder(int subject) {
  char name[16];
  std::snprintf(name, sizeof name, "s%03d", subject);
  return name;
}

ParticipantResult run_participant(const Study& s, int subject) {
  const ParticipantPlan plan = plan_participant(s.design, subject);
  const fs::path folder = s.dir / subject_folder(subject);
  fs::create_directories(folder);
  ParticipantResult result;
  std::optional<haptics::ForceCalibration> practice;
  for (std::size_t i = 0; i < plan.blocks.size(); ++i) {
    const BlockRun b{s, plan, i, folder};
    const fs::path rows_path = folder / (block_name(b) + ".rows.json");
    if (auto saved = load_saved(rows_path)) {
      if (saved->practice) practice = saved->practice;
      for (Row& r : saved->rows) result.rows.push_back(std::move(r));
      continue;
    }
    if (interrupted()) {
      result.interrupted = true;
      return result;
    }
    haptics::ForceCalibration collected;
    const bool collects = plan.blocks[i].collects_practice;
    const BlockOutcome o =
        play_block(b, practice ? &*practice : nullptr, collects ? &collected : nullptr);
    if (o.stats.end == RunEnd::kInterrupted) {
      result.interrupted = true;
      return result;
    }
    if (collects) practice = collected;
    if (o.stats.end != RunEnd::kTrials) ++result.failed_blocks;
    result.simulated_s += o.summary.value("simulated_s", 0.0);
    const std::vector<Row> rows = block_rows(plan, i, o.summary);
    save_block(rows_path, rows, o.stats, collects ? &collected : nullptr);
    for (const Row& r : rows) result.rows.push_back(r);
  }
  return result;
}

// one line per participant when stderr is no terminal, a bar when it is
class Progress {
 public:
  explicit Progress(int subjects)
      : bar_(subjects, "participants"), subjects_(subjects), terminal_(bar_.enabled()) {}
  void done(int subject, const ParticipantResult& r) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (terminal_) {
      bar_.update(done_);
      return;
    }
    std::fprintf(stderr, "participant %d done (%d of %d): %zu trials, %.1f s simulated%s\n",
                 subject, done_, subjects_, r.rows.size(), r.simulated_s,
                 r.interrupted ? ", interrupted" : "");
  }
  void finish() {
    if (terminal_) bar_.finish();
  }

 private:
  render::ProgressBar bar_;
  int subjects_;
  bool terminal_;
  int done_ = 0;
  std::mutex mutex_;
};

// the participants on `jobs` threads; each result lands in its subject's slot,
// so the rows come out in subject order whatever the threads' timing
std::vector<ParticipantResult> run_participants(const Study& s) {
  std::vector<ParticipantResult> results(static_cast<std::size_t>(s.subjects));
  std::atomic<int> next{1};
  Progress progress(subjects_in_shard(s));
  // the first error of any thread ends the study on the main thread (an
  // exception leaving a thread would end the program without a word)
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (int i = next++; i <= s.subjects; i = next++) {
      if (!in_shard(s, i)) continue;
      try {
        results[static_cast<std::size_t>(i - 1)] = run_participant(s, i);
        progress.done(i, results[static_cast<std::size_t>(i - 1)]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> threads;
    for (int j = 0; j < s.jobs; ++j) threads.emplace_back(work);
  }
  progress.finish();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace

void add_experiment_options(CLI::App& app, ExperimentOptions& o) {
  app.add_option("--design", o.design, "exp1 (thesis §3.3) or exp2 (§3.4)")->required();
  app.add_option("--subjects", o.subjects, "simulated participants, 1..9999 (default 1)")
      ->type_name("N");
  app.add_option("--out", o.out_dir, "the study's folder (new, or --resume)")->required();
  app.add_option("--seed", o.seed, "the study's seed, 0..2^64-1 (default 1)");
  app.add_option("--jobs", o.jobs, "participants played at once, 1..256 (default 1)")
      ->type_name("J");
  app.add_option("--persona", o.persona,
                 "the participants' persona: novice (default), expert, dominant, submissive, "
                 "unaware; each draws its own parameters from the seed");
  app.add_option("--shard", o.shard,
                 "I/N: play only the I-th of N disjoint parts of the participants (join the "
                 "parts with hapticboard merge; docs/cluster.md)")
      ->type_name("I/N");
  app.add_flag("--resume", o.resume, "go on with the study in --out at its first unplayed block");
}

int do_experiment(const ExperimentOptions& o) {
  catch_interrupts();
  const Study s = parse_study(o);
  open_study(s);
  const std::vector<ParticipantResult> results = run_participants(s);
  std::vector<Row> rows;
  bool stopped = false;
  int failed = 0;
  for (const ParticipantResult& r : results) {
    stopped = stopped || r.interrupted;
    failed += r.failed_blocks;
    rows.insert(rows.end(), r.rows.begin(), r.rows.end());
  }
  if (stopped) {
    std::fprintf(stderr,
                 "hapticboard: interrupted; every block played is kept: go on with "
                 "hapticboard experiment ... --resume\n");
    return kExitInterrupted;
  }
  AtomicFile csv((s.dir / "trials.csv").string());
  csv.write(tidy_csv(rows));
  csv.commit();
  std::printf("%zu trials of %d participants: %s\n", rows.size(), subjects_in_shard(s),
              (s.dir / "trials.csv").string().c_str());
  if (failed > 0) {
    std::fprintf(stderr, "hapticboard: %d blocks did not finish their trials in time\n", failed);
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace hb::game::app
