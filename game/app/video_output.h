#pragma once
// Renders a run into a PNG sequence or a video: frame k shows the state of
// the tick nearest t = k / fps (integer arithmetic, no drift over a long
// run). Used live by `hapticboard run` and after the fact by
// `hapticboard render`, with the same frame states, so both give the same
// frames.

#include <memory>
#include <optional>
#include <string>

#include "game/scene_builder.h"
#include "render/frame_sink.h"
#include "render/renderer.h"

namespace hb::game::app {

struct VideoChoices {
  std::string frames_dir;  // --frames
  std::string video_path;  // --video
  int fps = 30;
  int width_px = 1280;
  int height_px = 720;
  bool overlay = false;
};

// parses "WxH"; throws InputError naming --size
void parse_size(const std::string& text, VideoChoices& choices);

// how long an end-of-trial message stays on screen
inline constexpr double kMessageShown_s = 3.0;

class VideoOutput {
 public:
  // throws InputError (a render error: missing mesh, font, ffmpeg, folder)
  VideoOutput(const VideoChoices& choices, SceneContext context, double dt_s);
  ~VideoOutput();

  // whether tick `tick` is the next frame's tick
  bool wants(std::int64_t tick) const noexcept;
  // the tick's state; draws a frame when the tick is a frame's tick
  void on_tick(std::int64_t tick, const FrameState& state);
  // an end-of-trial message at time t
  void on_message(double t_s, std::string text);
  // drains the encoder and moves the output into place
  // `final_state`: the run's last tick (the log's last row)
  void finish(const FrameState& final_state);
  std::int64_t frames() const noexcept { return frame_; }

 private:
  std::int64_t tick_of_frame(std::int64_t frame) const noexcept;

  VideoChoices choices_;
  SceneContext context_;
  std::int64_t ticks_per_s_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::FrameSink> sink_;
  std::int64_t frame_ = 0;
  std::optional<std::string> message_;
  double message_until_s_ = -1.0;
};

}  // namespace hb::game::app
