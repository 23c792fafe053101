#include "render/renderer.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <string>

#include "render/gl_context.h"
#include "render/scene_painter.h"
#include "render/text_layout.h"
#include "render/text_painter.h"

namespace hb::render {
namespace {

// the panels behind the message and the researcher text
constexpr Color kPanelColour{0.0f, 0.0f, 0.0f};
constexpr float kPanelOpacity = 0.55f;

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// one background colour per row: the style's vertical gradient
void fill_gradient(const BoardStyle& style, int height_px, std::vector<std::uint8_t>& rows) {
  rows.resize(static_cast<std::size_t>(height_px) * 3);
  for (int y = 0; y < height_px; ++y) {
    const float t =
        height_px > 1 ? static_cast<float>(y) / static_cast<float>(height_px - 1) : 0.0f;
    const Color& a = style.background_top;
    const Color& b = style.background_bottom;
    std::uint8_t* p = &rows[static_cast<std::size_t>(y) * 3];
    p[0] = to_byte(a.r + (b.r - a.r) * t);
    p[1] = to_byte(a.g + (b.g - a.g) * t);
    p[2] = to_byte(a.b + (b.b - a.b) * t);
  }
}

// GL left the background at alpha 0 and black, and edge pixels premultiplied
// by their coverage: out = rgb + background * (1 - alpha)
void compose_rgb(const std::uint8_t* rgba, const std::vector<std::uint8_t>& gradient,
                 Frame& frame) {
  const std::size_t w = static_cast<std::size_t>(frame.width_px);
  for (int y = 0; y < frame.height_px; ++y) {
    const std::uint8_t* bg = &gradient[static_cast<std::size_t>(y) * 3];
    const std::uint8_t* in = rgba + static_cast<std::size_t>(y) * w * 4;
    std::uint8_t* out = frame.pixel(0, y);
    for (std::size_t x = 0; x < w; ++x) {
      const unsigned free = 255u - in[4 * x + 3];
      for (std::size_t c = 0; c < 3; ++c) {
        const unsigned v = in[4 * x + c] + (bg[c] * free + 127u) / 255u;
        out[3 * x + c] = static_cast<std::uint8_t>(v > 255u ? 255u : v);
      }
    }
  }
}

PixelRect grown(PixelRect r, int by_px) {
  return {r.x0 - by_px, r.y0 - by_px, r.x1 + by_px, r.y1 + by_px};
}

void draw_overlay_text(Frame& frame, Font& font, const std::vector<std::string>& lines,
                       const TextLayout& layout) {
  if (lines.empty()) return;
  const TextStyle& s = layout.overlay;
  const int line_px = s.size_px * 5 / 4;
  const int pad_px = s.size_px / 2;
  int width_px = 0;
  for (const std::string& line : lines)
    width_px = std::max(width_px, measure_text(font, line, s.size_px).x1);
  const int x0 = layout.margin_px;
  const int y0 = layout.margin_px;
  const int rows = static_cast<int>(lines.size());
  shade_rect(frame, {x0, y0, x0 + width_px + 2 * pad_px, y0 + rows * line_px + 2 * pad_px},
             kPanelColour, kPanelOpacity);
  for (int i = 0; i < rows; ++i) {
    draw_text_at_baseline(frame, font, lines[static_cast<std::size_t>(i)], x0 + pad_px,
                          y0 + pad_px + i * line_px + s.size_px, s);
  }
}

void draw_texts(Frame& frame, Font& font, const Scene& scene) {
  const TextLayout layout = text_layout(frame.width_px, frame.height_px);
  const int cx = frame.width_px / 2;
  const int cy = frame.height_px / 2;
  if (scene.overlay.visible) draw_overlay_text(frame, font, scene.overlay.text_lines, layout);
  if (scene.texts.trial) {
    draw_text(frame, font, *scene.texts.trial, frame.width_px - layout.margin_px, layout.margin_px,
              TextAnchor::kTopRight, layout.trial);
  }
  if (scene.texts.message) {
    const PixelRect box = measure_text(font, *scene.texts.message, layout.message.size_px);
    const int pad = layout.message.size_px / 2;
    shade_rect(frame,
               grown({cx - box.width() / 2, cy - box.height() / 2, cx + box.width() / 2,
                      cy + box.height() / 2},
                     pad),
               kPanelColour, kPanelOpacity);
    draw_text(frame, font, *scene.texts.message, cx, cy, TextAnchor::kCentre, layout.message);
  }
  if (scene.texts.countdown) {
    draw_text(frame, font, std::to_string(*scene.texts.countdown), cx, cy, TextAnchor::kCentre,
              layout.countdown);
  }
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& o)
      : font(o.font_path),
        gl(o.width_px, o.height_px, o.msaa_samples),
        painter(resolve_mesh_paths(o.meshes, o.assets_dir)) {
    frame.width_px = o.width_px;
    frame.height_px = o.height_px;
    frame.rgb.resize(static_cast<std::size_t>(o.width_px) * static_cast<std::size_t>(o.height_px) *
                     3);
  }

  // the painter's buffers belong to this context, whichever renderer drew last
  ~Impl() { gl.use(); }

  Font font;
  GlContext gl;
  ScenePainter painter;
  Frame frame;
  std::vector<std::uint8_t> gradient;
  RenderTiming timing;
};

Renderer::Renderer(const RendererOptions& options) {
  assert(options.width_px > 0 && options.height_px > 0);
  impl_ = std::make_unique<Impl>(options);
}

Renderer::~Renderer() = default;

const Frame& Renderer::draw(const Scene& scene, const Camera& camera) {
  draw_into(scene, camera, impl_->frame);
  return impl_->frame;
}

void Renderer::draw_into(const Scene& scene, const Camera& camera, Frame& out) {
  assert(camera.width_px == width_px() && camera.height_px == height_px());
  assert(out.width_px == width_px() && out.height_px == height_px());
  assert(out.rgb.size() ==
         static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px) * 3);
  Impl& m = *impl_;
  auto t0 = Clock::now();
  m.gl.begin_frame();
  m.painter.paint(scene, camera);
  m.gl.finish_drawing();
  m.timing.draw_ms = ms_since(t0);
  t0 = Clock::now();
  fill_gradient(scene.board.style, out.height_px, m.gradient);
  compose_rgb(m.gl.read_rgba(), m.gradient, out);
  m.timing.readback_ms = ms_since(t0);
  t0 = Clock::now();
  draw_texts(out, m.font, scene);
  m.timing.text_ms = ms_since(t0);
}

Camera Renderer::camera_for(const Board& board) const {
  return board_camera(board, width_px(), height_px());
}

const RenderTiming& Renderer::last_timing() const noexcept {
  return impl_->timing;
}
int Renderer::width_px() const noexcept {
  return impl_->gl.width_px();
}
int Renderer::height_px() const noexcept {
  return impl_->gl.height_px();
}

}  // namespace hb::render
