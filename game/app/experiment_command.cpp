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
#include "game/app/device_session.h"
#include "game/app/exit_status.h"
#include "game/app/experiment_block.h"
#include "game/app/experiment_design.h"
#include "game/app/experiment_rows.h"
#include "game/app/experiment_study.h"
#include "game/app/interrupt.h"
#include "game/app/operator_console.h"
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

// --stylus simulated or udp:PORT, and what goes with each
void parse_stylus(const ExperimentOptions& o, Study& s) {
  s.stylus = o.stylus;
  s.realtime = o.realtime;
  s.bind = o.bind;
  const bool udp = is_udp_stylus(o.stylus);
  if (!udp && o.stylus != "simulated") {
    throw InputError("", 0, "--stylus", "expected simulated or udp:PORT, got " + quote(o.stylus));
  }
  if (udp) parse_whole(o.stylus.substr(4), "--stylus udp:PORT", 1, 65535);
  if (udp && !o.realtime) {
    throw InputError("", 0, "--stylus", "udp:PORT needs --realtime (a person plays in real time)");
  }
  if (udp && o.given.count("--persona") > 0) {
    throw InputError("", 0, "--persona", "applies only to --stylus simulated");
  }
  if (!udp && o.given.count("--bind") > 0) {
    throw InputError("", 0, "--bind", "applies only to --stylus udp:PORT");
  }
  if (o.realtime && s.jobs > 1) {
    throw InputError("", 0, "--jobs",
                     "a study in real time plays one participant at a time (give --jobs 1)");
  }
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
  s.level_path = o.level;
  s.config_path = o.config;
  parse_shard(o.shard, s);
  parse_stylus(o, s);
  s.log_trials = parse_trial_selection(o.log_trials, "--log-trials");
  s.video_trials = parse_trial_selection(o.video_trials, "--video-trials");
  if (o.log_format != "csv" && o.log_format != "csv.zst" && o.log_format != "h5" &&
      o.log_format != "delta.h5") {
    throw InputError("", 0, "--log-format",
                     "expected csv, csv.zst, h5 or delta.h5, got " + quote(o.log_format));
  }
  s.log_extension = "." + o.log_format;
  return s;
}

// the level and config are read (and refused) before anything is written
void check_setup(const Study& s) {
  RunChoices c;
  c.game = s.design == Design::kExp1 ? GameVersion::kOriginal : GameVersion::kModified;
  c.level_path = s.level_path;
  c.config_path = s.config_path;
  c.stylus = s.stylus;
  for (const Block& k : plan_participant(s.design, 1).blocks) {
    c.condition = to_string(k.condition);
    make_run_setup(c);
  }
}

json participant_json(const Study& s, const ParticipantPlan& plan) {
  const std::uint64_t seed = subject_seed(s.seed, plan.subject);
  json p = {{"subject", plan.subject},
            {"seed", seed},
            {"order", plan.order_label},
            {"blocks", plan.blocks.size()}};
  if (simulated(s)) p["player"] = player_params_json(player::draw_subject(s.persona, seed));
  return p;
}

json manifest_json(const Study& s) {
  json m = {{"program", "hapticboard"}, {"version", HB_VERSION},  {"design", to_string(s.design)},
            {"seed", s.seed},           {"subjects", s.subjects}, {"stylus", s.stylus},
            {"realtime", s.realtime}};
  if (simulated(s)) m["persona"] = player::to_string(s.persona);
  if (!s.level_path.empty()) m["level"] = s.level_path;
  if (!s.config_path.empty()) m["config"] = s.config_path;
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

struct ParticipantResult {
  std::vector<Row> rows;
  bool interrupted = false;
  // real time: the device failed, or a block ran out of time; the study stops
  bool stopped = false;
  int failed_blocks = 0;
  double simulated_s = 0.0;
};

std::string trial_range(const Block& k, int left) {
  const int first = k.first_trial + k.trials - left;
  const int last = k.first_trial + k.trials - 1;
  std::string r = first == last ? "trial " + std::to_string(first)
                                : "trials " + std::to_string(first) + "-" + std::to_string(last);
  if (left < k.trials) r += " (played on from an interrupted block)";
  return r;
}

// what the operator is told and asked before a block, and the break before
// it (only when the block before it was played in this sitting); false:
// interrupted
bool before_block(OperatorConsole& op, BlockRun& b, bool first_of_sitting) {
  const Block& k = b.plan.blocks[b.index];
  if (first_of_sitting) {
    const std::string who = simulated(b.study) ? "simulated participant " : "participant ";
    if (!op.wait_for_enter(who + std::to_string(b.plan.subject) + " of " +
                           std::to_string(b.study.subjects) + " (order " + b.plan.order_label +
                           "): press Enter when they are at the device"))
      return false;
  } else if (k.break_before_s > 0.0) {
    const std::optional<double> taken = op.take_break(k.break_before_s, k.break_reason);
    if (!taken) return false;
    b.break_taken_s = *taken;
  }
  char line[256];
  std::snprintf(line, sizeof line, "next: block %zu of %zu, %s (%s), %s: press Enter to start",
                b.index + 1, b.plan.blocks.size(), to_string(k.condition), to_string(k.phase),
                trial_range(k, trials_left(b)).c_str());
  return op.wait_for_enter(line);
}

void after_block(OperatorConsole& op, const BlockRun& b, const BlockResult& r) {
  std::string line = "block " + std::to_string(b.index + 1) + " ";
  if (r.end == RunEnd::kInterrupted) {
    op.say(line + "interrupted: its finished trials are kept; --resume plays on from the next");
    return;
  }
  line += r.trials_left == 0 ? "done" : "stopped (" + std::string(to_string(r.end)) + ")";
  line += "; completion times (s):";
  for (const Row& row : r.rows) {
    if (row.contains("completion_time_s")) line += " " + row["completion_time_s"].dump();
  }
  op.say(line);
}

ParticipantResult run_participant(const Study& s, int subject, OperatorConsole* op) {
  const ParticipantPlan plan = plan_participant(s.design, subject);
  const fs::path folder = s.dir / subject_folder(subject);
  fs::create_directories(folder);
  ParticipantResult result;
  std::optional<haptics::ForceCalibration> practice;
  // a simulated participant takes what it learnt into the next block
  std::optional<player::Learnt> learnt;
  bool first_of_sitting = true;
  for (std::size_t i = 0; i < plan.blocks.size(); ++i) {
    BlockRun b{s, plan, i, folder};
    if (auto saved = saved_block(b)) {
      if (saved->practice) practice = saved->practice;
      if (saved->learnt) learnt = saved->learnt;
      for (Row& r : saved->rows) result.rows.push_back(std::move(r));
      continue;
    }
    if (interrupted() || (op != nullptr && !before_block(*op, b, first_of_sitting))) {
      result.interrupted = true;
      return result;
    }
    first_of_sitting = false;
    const BlockResult o =
        play_block(b, {practice ? &*practice : nullptr, learnt ? &*learnt : nullptr});
    if (op != nullptr) after_block(*op, b, o);
    if (o.end == RunEnd::kInterrupted) {
      result.interrupted = true;
      return result;
    }
    if (o.practice) practice = o.practice;
    if (o.learnt) learnt = o.learnt;
    result.simulated_s += o.played_s;
    for (const Row& r : o.rows) result.rows.push_back(r);
    if (o.end == RunEnd::kTrials) continue;
    ++result.failed_blocks;
    // a person's block that failed (a device gone silent) stops the study
    if (s.realtime) {
      result.stopped = true;
      return result;
    }
  }
  return result;
}

// a study in real time: one participant after another, the operator told
// what comes next on the terminal (stderr)
std::vector<ParticipantResult> run_participants_live(const Study& s) {
  std::vector<ParticipantResult> results(static_cast<std::size_t>(s.subjects));
  OperatorConsole op(STDIN_FILENO, stderr);
  for (int i = 1; i <= s.subjects; ++i) {
    if (!in_shard(s, i)) continue;
    ParticipantResult& r = results[static_cast<std::size_t>(i - 1)];
    r = run_participant(s, i, &op);
    if (r.interrupted || r.stopped) break;
  }
  return results;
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
  if (s.realtime) return run_participants_live(s);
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
        results[static_cast<std::size_t>(i - 1)] = run_participant(s, i, nullptr);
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

void add_people_options(CLI::App& app, ExperimentOptions& o) {
  app.add_option("--stylus", o.stylus,
                 "simulated (default) or udp:PORT: a person at a device, with --realtime "
                 "(docs/experiments.md, \"A study with people\")")
      ->type_name("KIND");
  app.add_flag("--realtime", o.realtime,
               "play in wall-clock time, one participant at a time, the operator told what "
               "comes next on the terminal and the breaks timed");
  app.add_option("--bind", o.bind, "the address a udp:PORT device listens on (default 127.0.0.1)")
      ->type_name("ADDRESS");
}

void add_file_options(CLI::App& app, ExperimentOptions& o) {
  app.add_option("--level", o.level, "the study's level (default: the design's game's level)")
      ->type_name("PATH");
  app.add_option("--config", o.config, "JSON file overriding model parameters (docs/config.md)")
      ->type_name("PATH");
  app.add_option("--log-trials", o.log_trials,
                 "the trials whose block gets a 1 kHz log: all, practice, evaluation, post, a "
                 "condition (EC) or CONDITION:TRIAL (EC:5), comma-separated (default none)")
      ->type_name("LIST");
  app.add_option("--video-trials", o.video_trials,
                 "the trials whose block gets an H.264 video, as --log-trials (default none)")
      ->type_name("LIST");
  app.add_option("--log-format", o.log_format,
                 "the logs' format: h5 (default), delta.h5 (smaller; other readers need its "
                 "plugin), csv.zst or csv")
      ->type_name("EXT");
}

}  // namespace

void add_experiment_options(CLI::App& app, ExperimentOptions& o) {
  app.add_option("--design", o.design, "exp1 (thesis §3.3) or exp2 (§3.4)")->required();
  app.add_option("--subjects", o.subjects, "participants, 1..9999 (default 1)")->type_name("N");
  app.add_option("--out", o.out_dir, "the study's folder (new, or --resume)")->required();
  app.add_option("--seed", o.seed, "the study's seed, 0..2^64-1 (default 1)");
  app.add_option("--jobs", o.jobs, "participants played at once, 1..256 (default 1)")
      ->type_name("J");
  app.add_option("--persona", o.persona,
                 "the participants: population (default: a sample of the whole population), or "
                 "one region of it: novice, expert, dominant, submissive, unaware; each "
                 "subject's traits and parameters are drawn from its seed");
  app.add_option("--shard", o.shard,
                 "I/N: play only the I-th of N disjoint parts of the participants (join the "
                 "parts with hapticboard merge; docs/cluster.md)")
      ->type_name("I/N");
  add_people_options(app, o);
  add_file_options(app, o);
  app.add_flag("--resume", o.resume,
               "go on with the study in --out: at its first unplayed block, or in real time at "
               "its first unfinished trial");
}

// a study in real time stopped by a failed block (a device gone silent)
int stopped_study() {
  std::fprintf(stderr,
               "hapticboard: the study stopped on a block that failed (see its events); every "
               "finished trial is kept: go on with hapticboard experiment ... --resume\n");
  return kExitRuntime;
}

int do_experiment(const ExperimentOptions& o) {
  catch_interrupts();
  const Study s = parse_study(o);
  check_setup(s);
  open_study(s);
  std::vector<ParticipantResult> results;
  try {
    results = run_participants(s);
  } catch (const std::runtime_error& e) {
    if (!s.realtime || dynamic_cast<const InputError*>(&e) != nullptr) throw;
    std::fprintf(stderr, "hapticboard: %s\n", e.what());
    return stopped_study();
  }
  std::vector<Row> rows;
  bool interrupted_study = false;
  bool stopped = false;
  int failed = 0;
  for (const ParticipantResult& r : results) {
    interrupted_study = interrupted_study || r.interrupted;
    stopped = stopped || r.stopped;
    failed += r.failed_blocks;
    rows.insert(rows.end(), r.rows.begin(), r.rows.end());
  }
  if (interrupted_study) {
    std::fprintf(stderr,
                 "hapticboard: interrupted; every %s played is kept: go on with "
                 "hapticboard experiment ... --resume\n",
                 s.realtime ? "trial" : "block");
    return kExitInterrupted;
  }
  if (stopped) return stopped_study();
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
