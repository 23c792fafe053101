#include "game/app/operator_console.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <thread>

#include "game/app/interrupt.h"

namespace hb::game::app {
namespace {

using Clock = std::chrono::steady_clock;

// how often a wait looks at Ctrl-C and redraws a break's countdown
constexpr int kPollInterval_ms = 100;
// longer breaks (exp1's three days between sessions) are ended by the operator
constexpr double kLongestCountedBreak_s = 3600.0;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

OperatorConsole::OperatorConsole(int input_fd, std::FILE* out) noexcept
    : fd_(input_fd), out_(out), terminal_(isatty(fileno(out)) == 1) {}

void OperatorConsole::say(const std::string& line) {
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void OperatorConsole::note_closed() {
  if (closed_said_) return;
  closed_said_ = true;
  say("(no operator input: standard input is closed; going on without waiting for Enter)");
}

// reads what the operator typed; counts its Enters; false at the input's end
bool OperatorConsole::read_some() {
  char buffer[256];
  const ssize_t n = read(fd_, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) {
    closed_ = true;
    return false;
  }
  for (ssize_t i = 0; i < n; ++i) pending_enters_ += buffer[i] == '\n' ? 1 : 0;
  return true;
}

OperatorConsole::Key OperatorConsole::wait_key(double timeout_s) {
  const Clock::time_point start = Clock::now();
  for (;;) {
    if (pending_enters_ > 0) {
      --pending_enters_;
      return Key::kEnter;
    }
    if (interrupted()) return Key::kInterrupted;
    // no operator: a wait for Enter ends at once, a timed wait runs out
    if (closed_ && timeout_s < 0.0) return Key::kClosed;
    const double left_s = timeout_s < 0.0 ? 1e9 : timeout_s - seconds_since(start);
    if (left_s <= 0.0) return Key::kTimeout;
    const int wait_ms =
        static_cast<int>(std::ceil(std::min(left_s * 1000.0, double{kPollInterval_ms})));
    if (closed_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
      continue;
    }
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, wait_ms) > 0) read_some();
  }
}

bool OperatorConsole::wait_for_enter(const std::string& prompt) {
  say(prompt);
  const Key k = wait_key(-1.0);
  if (k == Key::kClosed) note_closed();
  return k != Key::kInterrupted;
}

std::optional<double> OperatorConsole::take_break(double length_s, const std::string& reason) {
  const Clock::time_point start = Clock::now();
  if (length_s > kLongestCountedBreak_s) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "break of %.0f h (%s): stop here with Ctrl-C and go on later with --resume, or "
                  "press Enter to go on now",
                  length_s / 3600.0, reason.c_str());
    if (!wait_for_enter(line)) return std::nullopt;
    return seconds_since(start);
  }
  char line[256];
  std::snprintf(line, sizeof line, "break of %.4g s (%s); Enter ends it early", length_s,
                reason.c_str());
  say(line);
  for (;;) {
    const double left_s = length_s - seconds_since(start);
    if (left_s <= 0.0) break;
    if (terminal_) {
      std::fprintf(out_, "\r  %4.0f s left ", std::ceil(left_s));
      std::fflush(out_);
    }
    // a closed input cannot end the break: it runs its whole length
    const Key k = wait_key(std::min(left_s, 1.0));
    if (k == Key::kInterrupted) return std::nullopt;
    if (k == Key::kEnter) break;
  }
  const double taken_s = seconds_since(start);
  std::snprintf(line, sizeof line, "%sbreak over after %.0f s", terminal_ ? "\r" : "", taken_s);
  say(line);
  return taken_s;
}

}  // namespace hb::game::app
