#include "render/frame_queue.h"

#include <algorithm>
#include <cassert>
#include <chrono>

#include "render/frame_sink.h"

namespace hb::render {

FrameQueue::FrameQueue(int slot_count, int width_px, int height_px) {
  assert(slot_count > 0);
  slots_.resize(static_cast<std::size_t>(slot_count));
  for (int i = 0; i < slot_count; ++i) {
    Frame& f = slots_[static_cast<std::size_t>(i)];
    f.width_px = width_px;
    f.height_px = height_px;
    f.rgb.resize(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3);
    free_.push_back(i);
  }
}

Frame* FrameQueue::acquire(double& waited_ms) {
  assert(lent_ < 0);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  slot_free_.wait(lock, [&] { return !free_.empty() || aborted_; });
  waited_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (aborted_) return nullptr;
  lent_ = free_.back();
  free_.pop_back();
  return &slots_[static_cast<std::size_t>(lent_)];
}

void FrameQueue::submit() {
  assert(lent_ >= 0);
  std::lock_guard lock(mutex_);
  jobs_.push_back({lent_, next_index_++});
  lent_ = -1;
  job_ready_.notify_one();
}

double FrameQueue::push(const Frame& frame) {
  double waited_ms = 0.0;
  Frame* slot = acquire(waited_ms);
  if (slot == nullptr) return waited_ms;
  // the copy runs unlocked: the slot is ours until it is queued
  assert(slot->rgb.size() == frame.rgb.size());
  std::copy(frame.rgb.begin(), frame.rgb.end(), slot->rgb.begin());
  submit();
  return waited_ms;
}

std::optional<FrameQueue::Job> FrameQueue::pop() {
  std::unique_lock lock(mutex_);
  job_ready_.wait(lock, [&] { return !jobs_.empty() || closed_ || aborted_; });
  if (jobs_.empty() || aborted_) return std::nullopt;
  const Job job = jobs_.front();
  jobs_.pop_front();
  return job;
}

void FrameQueue::release(int slot) {
  std::lock_guard lock(mutex_);
  free_.push_back(slot);
  slot_free_.notify_one();
}

void FrameQueue::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  job_ready_.notify_all();
}

void FrameQueue::abort() {
  std::lock_guard lock(mutex_);
  aborted_ = true;
  jobs_.clear();
  job_ready_.notify_all();
  slot_free_.notify_all();
}

void push_counted(FrameQueue& queue, const Frame& frame, SinkStats& stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const double waited_ms = queue.push(frame);
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  stats.wait_ms += waited_ms;
  stats.copy_ms += total_ms - waited_ms;
  ++stats.frames;
}

Frame* acquire_counted(FrameQueue& queue, SinkStats& stats) {
  double waited_ms = 0.0;
  Frame* slot = queue.acquire(waited_ms);
  stats.wait_ms += waited_ms;
  return slot;
}

void submit_counted(FrameQueue& queue, SinkStats& stats) {
  queue.submit();
  ++stats.frames;
}

}  // namespace hb::render
