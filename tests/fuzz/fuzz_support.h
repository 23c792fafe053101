#pragma once
// What every fuzz target shares: the rule for exceptions and a scratch
// folder in a tmpfs for the parsers that only take a path.
//
// A parser signals bad input by throwing hb::game::InputError; that is the
// expected outcome for most inputs and is swallowed here. Any other exception
// leaving a parser is a finding: it is printed with its type and the process
// aborts, so libFuzzer saves the input as a crash.

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>

#include <signal.h>
#include <unistd.h>

#include "game/input_error.h"

namespace hb::fuzz {

template <typename F>
void expect_only_input_errors(F&& parse) {
  try {
    parse();
  } catch (const game::InputError&) {
    // bad input, told as bad input: fine
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s escaped the parser: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-std exception escaped the parser\n");
    std::abort();
  }
}

// a folder of this process in /dev/shm (or the temporary folder when there is
// no /dev/shm), removed at exit; inputs written there never touch a disk.
// libFuzzer mostly ends with _Exit, skipping atexit: the folders
// of processes that are gone are removed when the next one starts
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path base = "/dev/shm";
    if (!fs::is_directory(base, ec) || access(base.c_str(), W_OK) != 0)
      base = fs::temp_directory_path();
    for (const auto& old : fs::directory_iterator(base, ec)) {
      const std::string name = old.path().filename().string();
      if (name.rfind("hb-fuzz-", 0) != 0) continue;
      const long pid = std::strtol(name.c_str() + 8, nullptr, 10);
      if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        fs::remove_all(old.path(), ec);
    }
    fs::path d = base / ("hb-fuzz-" + std::to_string(getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(scratch_dir(), ignored);
    });
    return d;
  }();
  return dir;
}

inline std::string write_scratch(const std::string& name, std::string_view bytes) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace hb::fuzz
