#pragma once
// An output file written under a temporary name and renamed into place by
// commit(), so that a failed or interrupted run leaves no half-written file.

#include <cstdio>
#include <string>
#include <string_view>

namespace hb::game::app {

class AtomicFile {
 public:
  // throws InputError naming `path` when it cannot be created
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes) noexcept;
  // flush, close and rename into place; throws std::runtime_error on failure
  void commit();
  const std::string& path() const noexcept { return path_; }
  bool failed() const noexcept { return failed_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace hb::game::app
