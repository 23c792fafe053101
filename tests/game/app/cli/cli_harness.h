#pragma once
// Runs build/hapticboard as a user would and collects what it printed.

#include <filesystem>
#include <string>
#include <vector>

namespace hb::test {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

// a fresh empty directory under the system's temp dir, removed by the caller
std::filesystem::path fresh_dir(const std::string& name);

// runs `hapticboard ARGS` (ARGS as a shell fragment, paths quoted by the caller)
Result run_hapticboard(const std::string& args);

// starts `hapticboard ARGS` in the background (output discarded); its pid
int spawn_hapticboard(const std::string& args);

// waits for a spawned run; its exit status, or -1 when a signal killed it
int wait_exit_status(int pid);

// a path in single quotes, for a shell fragment
std::string quoted(const std::filesystem::path& path);

void write_file(const std::filesystem::path& path, const std::string& text);
std::string read_file(const std::filesystem::path& path);

// FNV-1a, 64 bit, as 16 hex digits
std::string fnv1a64_hex(const std::string& bytes);

// the cells of one CSV line (no quoting)
std::vector<std::string> csv_cells(const std::string& line);

// the number of entries in a directory
std::size_t entries_in(const std::filesystem::path& dir);

}  // namespace hb::test
