#include "game/app/log_zst.h"

#include <zstd.h>

#include <cstring>
#include <stdexcept>

#include "game/app/log_csv.h"
#include "game/app/log_format.h"

namespace hb::game::app {
namespace {

// level 1: with the worker thread it is both smaller and cheaper here than
// the default 3 (docs/performance.md: 9.6 against 11.0 MB a minute)
constexpr int kZstdLevel = 1;
// one worker: the second core of the 2-core machine; the servo's own core
// stays free in real time (docs/realtime.md)
constexpr int kZstdWorkers = 1;
// text compressed at a time: a few hundred rows, so a call to zstd is rare
// and its fixed cost is spread over many ticks
constexpr std::size_t kTextBufferBytes = 256 * 1024;
// room left for one row before the buffer counts as full (a row is about
// 600 characters; format_log_row stops at the room it is given)
constexpr std::size_t kMaxRowBytes = 2048;

}  // namespace

ZstdCsvLog::ZstdCsvLog(std::string path)
    : file_(std::move(path)),
      cctx_(ZSTD_createCCtx()),
      text_(kTextBufferBytes),
      packed_(ZSTD_compressBound(kTextBufferBytes)) {
  if (cctx_ == nullptr) throw std::runtime_error(file_.path() + ": cannot start zstd");
  ZSTD_CCtx_setParameter(cctx_, ZSTD_c_compressionLevel, kZstdLevel);
  // compressed on zstd's own worker thread, off the tick's: the tick only
  // formats and copies its row (0 if this libzstd has no threads)
  ZSTD_CCtx_setParameter(cctx_, ZSTD_c_nbWorkers, kZstdWorkers);
  append(log_header() + "\n");
  // the first call sizes zstd's workspace, so no row's call allocates
  compress(Flush::kContinue);
}

ZstdCsvLog::~ZstdCsvLog() {
  ZSTD_freeCCtx(cctx_);
}

void ZstdCsvLog::append(std::string_view text) noexcept {
  if (text_used_ + text.size() > text_.size()) compress(Flush::kContinue);
  const std::size_t n = std::min(text.size(), text_.size() - text_used_);
  std::memcpy(text_.data() + text_used_, text.data(), n);
  text_used_ += n;
}

void ZstdCsvLog::write(const Sample& s) noexcept {
  if (text_used_ + kMaxRowBytes > text_.size()) compress(Flush::kContinue);
  char* row = text_.data() + text_used_;
  const std::size_t n = format_log_row(s, row, kMaxRowBytes - 1);
  row[n] = '\n';
  text_used_ += n + 1;
}

void ZstdCsvLog::compress(Flush how) noexcept {
  ZSTD_inBuffer in{text_.data(), text_used_, 0};
  const ZSTD_EndDirective mode = how == Flush::kEnd ? ZSTD_e_end : ZSTD_e_continue;
  for (;;) {
    ZSTD_outBuffer out{packed_.data(), packed_.size(), 0};
    const std::size_t left = ZSTD_compressStream2(cctx_, &out, &in, mode);
    if (ZSTD_isError(left)) {
      failed_ = true;
      break;
    }
    file_.write({packed_.data(), out.pos});
    const bool done = how == Flush::kEnd ? left == 0 : in.pos == in.size;
    if (done) break;
  }
  text_used_ = 0;
}

void ZstdCsvLog::mark_end(const char* reason, double t_s) {
  append(end_mark_line(reason, t_s));
}

void ZstdCsvLog::commit() {
  compress(Flush::kEnd);
  if (failed_) throw std::runtime_error(file_.path() + ": cannot write: zstd failed");
  file_.commit();
}

}  // namespace hb::game::app
