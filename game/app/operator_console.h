#pragma once
// The operator's side of a study played in real time (`hapticboard
// experiment --realtime`, a person at a device or a rehearsal with simulated
// participants): the terminal says what comes next, waits for the operator's
// Enter, and times the breaks (docs/experiments.md, "A study with people").
// Input is read from a file descriptor (the terminal's standard input) without
// blocking the caller past a Ctrl-C; output is one line per message.

#include <cstdio>
#include <optional>
#include <string>

namespace hb::game::app {

class OperatorConsole {
 public:
  // reads the operator's Enter from `input_fd`, writes to `out`
  OperatorConsole(int input_fd, std::FILE* out) noexcept;

  void say(const std::string& line);
  // shows `prompt` and waits for Enter; false when interrupted (Ctrl-C).
  // When the input is closed (no operator: stdin at its end) it goes on at
  // once, and says so the first time
  bool wait_for_enter(const std::string& prompt);
  // a break of `length_s` of wall-clock time, shown as it runs out; Enter
  // ends it early. Breaks longer than an hour are not counted down: the
  // operator ends them (or stops the study and resumes it later).
  // Returns the seconds the break took, or nothing when interrupted
  std::optional<double> take_break(double length_s, const std::string& reason);

 private:
  enum class Key { kEnter, kTimeout, kClosed, kInterrupted };
  // waits at most `timeout_s` (< 0: without end) for one Enter
  Key wait_key(double timeout_s);
  bool read_some();
  void note_closed();

  int fd_;
  std::FILE* out_;
  bool terminal_;
  bool closed_ = false;
  bool closed_said_ = false;
  int pending_enters_ = 0;
};

}  // namespace hb::game::app
