#pragma once
// `hapticboard experiment`: a study of the thesis's protocols (exp1, exp2)
// with simulated participants, or with people at a device in real time, one
// folder per participant, a manifest, and one tidy CSV of every trial
// (DIR/trials.csv). Design: docs/experiments.md.

#include <cstdint>
#include <set>
#include <string>

namespace CLI {
class App;
}

namespace hb::game::app {

struct ExperimentOptions {
  std::string design;  // exp1 or exp2
  std::string subjects = "1";
  std::string out_dir;
  std::string seed = "1";
  std::string jobs = "1";
  std::string persona = "population";  // a study stands for a sample of people
  std::string shard;                   // I/N: the I-th of N disjoint parts of the participants
  bool resume = false;
  std::string stylus = "simulated";  // or udp:PORT, with realtime
  bool realtime = false;
  std::string bind = "127.0.0.1";
  std::string level;
  std::string config;
  std::string log_trials;    // the trials whose blocks get a log
  std::string video_trials;  // ... and a video
  std::string log_format = "h5";
  std::set<std::string> given;  // the options given, by name (cli.cpp)
};

void add_experiment_options(CLI::App& app, ExperimentOptions& o);

// runs the study; throws InputError on bad options; returns the exit status
int do_experiment(const ExperimentOptions& o);

}  // namespace hb::game::app
