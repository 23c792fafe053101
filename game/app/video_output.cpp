#include "game/app/video_output.h"

#include <cmath>

#include "game/input_error.h"
#include "game/text_file.h"
#include "render/png_sequence_sink.h"
#include "render/render_error.h"
#include "render/video_sink.h"

namespace hb::game::app {
namespace {

std::unique_ptr<render::FrameSink> make_sink(const VideoChoices& c) {
  if (!c.video_path.empty()) {
    render::VideoOptions v;
    v.width_px = c.width_px;
    v.height_px = c.height_px;
    v.fps = c.fps;
    return std::make_unique<render::VideoSink>(c.video_path, v);
  }
  render::PngSequenceOptions p;
  p.width_px = c.width_px;
  p.height_px = c.height_px;
  return std::make_unique<render::PngSequenceSink>(c.frames_dir, p);
}

// a replaced part overrides the project's default
void apply_picture(const PictureParams& p, render::RendererOptions& r) {
  const auto set = [](const std::string& from, std::filesystem::path& to) {
    if (!from.empty()) to = from;
  };
  set(p.board_mesh, r.meshes.board);
  set(p.ball_mesh, r.meshes.ball);
  set(p.cylinder_mesh, r.meshes.cylinder);
  set(p.half_sphere_mesh, r.meshes.half_sphere);
  set(p.robot_icon_mesh, r.meshes.robot_icon);
  set(p.human_icon_mesh, r.meshes.human_icon);
  set(p.font, r.font_path);
}

}  // namespace

void parse_size(const std::string& text, VideoChoices& c) {
  const std::size_t x = text.find('x');
  double w = 0, h = 0;
  if (x == std::string::npos || !parse_finite(std::string_view(text).substr(0, x), w) ||
      !parse_finite(std::string_view(text).substr(x + 1), h) || w < 16 || h < 16 || w > 7680 ||
      h > 4320 || w != std::floor(w) || h != std::floor(h)) {
    throw InputError("", 0, "--size",
                     "expected WxH in pixels (16..7680 x 16..4320), got " + quote(text));
  }
  c.width_px = static_cast<int>(w);
  c.height_px = static_cast<int>(h);
}

VideoOutput::VideoOutput(const VideoChoices& choices, SceneContext context, double dt_s)
    : choices_(choices), context_(std::move(context)), ticks_per_s_(std::llround(1.0 / dt_s)) {
  if (choices_.fps < 1 || choices_.fps > 1000) throw InputError("", 0, "--fps", "must be 1..1000");
  try {
    render::RendererOptions r;
    r.width_px = choices_.width_px;
    r.height_px = choices_.height_px;
    r.assets_dir = assets_dir();
    apply_picture(context_.picture, r);
    renderer_ = std::make_unique<render::Renderer>(r);
    sink_ = make_sink(choices_);
  } catch (const render::RenderError& e) {
    // the message names the file
    throw InputError("", 0, "", e.what());
  }
}

VideoOutput::~VideoOutput() = default;

std::int64_t VideoOutput::tick_of_frame(std::int64_t frame) const noexcept {
  // the tick nearest frame / fps seconds, in integers
  return (frame * ticks_per_s_ * 2 + choices_.fps) / (2 * choices_.fps);
}

bool VideoOutput::wants(std::int64_t tick) const noexcept {
  return tick == tick_of_frame(frame_);
}

void VideoOutput::on_tick(std::int64_t tick, const FrameState& state) {
  if (!wants(tick)) return;
  const bool show = message_ && state.t_s < message_until_s_;
  const render::Scene scene = build_scene(context_, state, show ? message_ : std::nullopt);
  renderer_->draw_into(scene, renderer_->camera_for(scene.board), sink_->acquire());
  sink_->submit();
  ++frame_;
}

void VideoOutput::on_message(double t_s, std::string text) {
  message_ = std::move(text);
  message_until_s_ = t_s + kMessageShown_s;
}

// a run that ends with its last trial ends on the message: hold the last
// picture until the message has been shown (the replay does the same)
void VideoOutput::finish(const FrameState& final_state) {
  if (message_) {
    FrameState held = final_state;
    for (;;) {
      held.t_s = static_cast<double>(tick_of_frame(frame_)) / static_cast<double>(ticks_per_s_);
      if (held.t_s >= message_until_s_) break;
      const render::Scene scene = build_scene(context_, held, message_);
      renderer_->draw_into(scene, renderer_->camera_for(scene.board), sink_->acquire());
      sink_->submit();
      ++frame_;
    }
  }
  sink_->finish();
}

}  // namespace hb::game::app
