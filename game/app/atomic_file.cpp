#include "game/app/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "game/input_error.h"

namespace hb::game::app {
namespace {

// large enough that a 1 kHz log is written in few system calls
constexpr std::size_t kBufferBytes = 1 << 20;

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".part" + std::to_string(getpid())) {
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(path_, 0, "", std::string("cannot create: ") + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  std::remove(temp_path_.c_str());
}

void AtomicFile::write(std::string_view bytes) noexcept {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) failed_ = true;
}

void AtomicFile::commit() {
  const bool flushed = std::fflush(file_) == 0 && !failed_;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed || std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw std::runtime_error(path_ + ": cannot write: " + reason);
  }
}

}  // namespace hb::game::app
