#include "render/text_painter.h"

#include <algorithm>
#include <cmath>

namespace hb::render {
namespace {

// U+FFFD stands in for bytes that are not UTF-8
constexpr char32_t kReplacement = 0xFFFD;

std::uint8_t blend(std::uint8_t dst, float src, float alpha) {
  const float v = static_cast<float>(dst) + (src * 255.0f - static_cast<float>(dst)) * alpha;
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f)));
}

void blend_pixel(Frame& frame, int x, int y, Color c, float alpha) {
  if (x < 0 || y < 0 || x >= frame.width_px || y >= frame.height_px) return;
  std::uint8_t* p = frame.pixel(x, y);
  p[0] = blend(p[0], c.r, alpha);
  p[1] = blend(p[1], c.g, alpha);
  p[2] = blend(p[2], c.b, alpha);
}

void blit_glyph(Frame& frame, const Glyph& g, int x0, int y0, Color colour, float opacity) {
  for (int row = 0; row < g.height_px; ++row) {
    for (int col = 0; col < g.width_px; ++col) {
      const std::uint8_t cover = g.coverage[static_cast<std::size_t>(row * g.width_px + col)];
      if (cover != 0) blend_pixel(frame, x0 + col, y0 + row, colour, opacity * cover / 255.0f);
    }
  }
}

// runs `f(glyph, left, top)` for each glyph of the text with the pen at (x, baseline)
template <typename F>
void for_each_glyph(Font& font, std::string_view utf8, int size_px, int x, int baseline, F f) {
  for (char32_t code : decode_utf8(utf8)) {
    const Glyph& g = font.glyph(code, size_px);
    f(g, x + g.left_px, baseline - g.top_px);
    x += g.advance_px;
  }
}

std::size_t utf8_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead >> 5) == 0x6) return 2;
  if ((lead >> 4) == 0xE) return 3;
  if ((lead >> 3) == 0x1E) return 4;
  return 0;
}

}  // namespace

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_length(lead);
    if (n == 0 || i + n > s.size()) {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    char32_t code = n == 1 ? lead : (lead & (0x7F >> n));
    for (std::size_t k = 1; k < n; ++k) {
      code = (code << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    }
    out.push_back(code);
    i += n;
  }
  return out;
}

PixelRect measure_text(Font& font, std::string_view utf8, int size_px) {
  PixelRect box{1 << 30, 1 << 30, -(1 << 30), -(1 << 30)};
  for_each_glyph(font, utf8, size_px, 0, 0, [&](const Glyph& g, int left, int top) {
    if (g.width_px == 0 || g.height_px == 0) return;
    box = {std::min(box.x0, left), std::min(box.y0, top), std::max(box.x1, left + g.width_px),
           std::max(box.y1, top + g.height_px)};
  });
  return box.empty() ? PixelRect{} : box;
}

PixelRect draw_text_at_baseline(Frame& frame, Font& font, std::string_view utf8, int x_px,
                                int baseline_px, const TextStyle& style) {
  const int d = style.shadow_offset_px;
  if (style.shadow_opacity > 0.0f && d != 0) {
    for_each_glyph(font, utf8, style.size_px, x_px + d, baseline_px + d,
                   [&](const Glyph& g, int left, int top) {
                     blit_glyph(frame, g, left, top, kBlack, style.shadow_opacity);
                   });
  }
  for_each_glyph(font, utf8, style.size_px, x_px, baseline_px,
                 [&](const Glyph& g, int left, int top) {
                   blit_glyph(frame, g, left, top, style.colour, 1.0f);
                 });
  PixelRect box = measure_text(font, utf8, style.size_px);
  return {box.x0 + x_px, box.y0 + baseline_px, box.x1 + x_px, box.y1 + baseline_px};
}

PixelRect draw_text(Frame& frame, Font& font, std::string_view utf8, int x_px, int y_px,
                    TextAnchor anchor, const TextStyle& style) {
  const PixelRect box = measure_text(font, utf8, style.size_px);
  int pen_x = x_px - box.x0;
  int baseline = y_px - box.y0;
  if (anchor == TextAnchor::kCentre) {
    pen_x = x_px - (box.x0 + box.x1) / 2;
    baseline = y_px - (box.y0 + box.y1) / 2;
  } else if (anchor == TextAnchor::kTopRight) {
    pen_x = x_px - box.x1;
  }
  return draw_text_at_baseline(frame, font, utf8, pen_x, baseline, style);
}

void shade_rect(Frame& frame, PixelRect rect, Color colour, float opacity) {
  const int x0 = std::max(rect.x0, 0);
  const int x1 = std::min(rect.x1, frame.width_px);
  const int y0 = std::max(rect.y0, 0);
  const int y1 = std::min(rect.y1, frame.height_px);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) blend_pixel(frame, x, y, colour, opacity);
  }
}

}  // namespace hb::render
