#pragma once
// The CSV log compressed with zstd as it is written (--log PATH.csv.zst): the
// same text as log_csv.h, so `zstd -d` or pandas (with `zstandard`) read it.

#include <array>
#include <string>
#include <vector>

#include "game/app/atomic_file.h"
#include "game/app/log_writer.h"

struct ZSTD_CCtx_s;

namespace hb::game::app {

class ZstdCsvLog final : public LogWriter {
 public:
  // throws InputError naming `path` when it cannot be created
  explicit ZstdCsvLog(std::string path);
  ~ZstdCsvLog() override;
  ZstdCsvLog(const ZstdCsvLog&) = delete;
  ZstdCsvLog& operator=(const ZstdCsvLog&) = delete;

  // formats the row into the preallocated text buffer; a full buffer is
  // compressed into the preallocated output buffer and handed to the file
  void write(const Sample& s) noexcept override;
  void mark_end(const char* reason, double t_s) override;
  // ends the zstd frame, then renames the file into place
  void commit() override;

 private:
  void append(std::string_view text) noexcept;
  // compresses the buffered text: kContinue keeps the frame open, kEnd ends it
  enum class Flush { kContinue, kEnd };
  void compress(Flush how) noexcept;

  AtomicFile file_;
  ZSTD_CCtx_s* cctx_ = nullptr;
  std::vector<char> text_;
  std::size_t text_used_ = 0;
  std::vector<char> packed_;
  bool failed_ = false;
};

}  // namespace hb::game::app
