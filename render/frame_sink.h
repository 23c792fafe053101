#pragma once
// Where rendered frames go: a PNG sequence or a video. write() copies the
// frame into a preallocated slot and returns while an encoder thread works,
// so drawing the next frame overlaps encoding this one.

#include <cstdint>

#include "render/frame.h"

namespace hb::render {

// only named by reference below; frame_queue.cpp defines the helpers and
// includes this header, so including frame_queue.h here made the two a loop
class FrameQueue;

struct SinkStats {
  std::int64_t frames = 0;
  double copy_ms = 0.0;         // copying frames into the queue (caller's thread)
  double wait_ms = 0.0;         // caller blocked on a full queue
  double encode_ms = 0.0;       // encoder thread busy (PNG: compressing; video: piping)
  double encoder_cpu_ms = 0.0;  // CPU time of the ffmpeg process, known after finish()
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // throws RenderError if an earlier frame failed to encode
  virtual void write(const Frame& frame) = 0;
  // zero-copy alternative to write(): draw straight into the next queue slot
  // (Renderer::draw_into), then submit it; blocks while the queue is full
  virtual Frame& acquire() = 0;
  virtual void submit() = 0;
  // waits for the queue to drain and moves the output into place; a video
  // destroyed without finish() leaves no file, a PNG sequence only whole frames
  virtual void finish() = 0;
  virtual SinkStats stats() const = 0;
};

// copies `frame` into the queue (blocking while it is full) and counts the
// copy and the wait in `stats`: the write() of every sink
void push_counted(FrameQueue& queue, const Frame& frame, SinkStats& stats);
// a free slot to draw into, its wait added to stats.wait_ms; nullptr when
// the queue was aborted (the sink says why)
Frame* acquire_counted(FrameQueue& queue, SinkStats& stats);
// hands the acquired slot on and counts the frame
void submit_counted(FrameQueue& queue, SinkStats& stats);

}  // namespace hb::render
