#include "engine/render/text_batch.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pushsim::engine {
namespace {

std::uint8_t toByte(float channel) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

// stb_easy_font indexes its glyph table by (c - 32) and has glyphs up to '~'
void sanitise(std::string_view text, std::vector<char>& out) {
  out.clear();
  for (char c : text) out.push_back(c >= 32 && c <= 126 ? c : '?');
  out.push_back('\0');
}

}  // namespace

int TextBatch::autoScale(int height) { return std::max(1, (height + 180) / 360); }

int TextBatch::textWidth(std::string_view text, int scale) {
  std::vector<char> buffer;
  sanitise(text, buffer);
  return stb_easy_font_width(buffer.data()) * scale;
}

void TextBatch::addText(float x, float y, std::string_view text, Rgba color, int scale) {
  // integer pixel positions keep the bitmap strokes crisp
  const float px = std::round(x);
  const float py = std::round(y);
  const float offset = static_cast<float>(std::max(1, scale / 2));
  addGlyphQuads(px + offset, py + offset, text, Rgba{0.0f, 0.0f, 0.0f, 0.75f * color.a}, scale);
  addGlyphQuads(px, py, text, color, scale);
}

void TextBatch::addGlyphQuads(float x, float y, std::string_view text, Rgba color, int scale) {
  sanitise(text, text_);
  // stb_easy_font needs about 270 bytes per character; give it room for the worst glyphs
  quads_.resize(text_.size() * 512 + 64);
  const int count = stb_easy_font_print(0.0f, 0.0f, text_.data(), nullptr, quads_.data(),
                                        static_cast<int>(quads_.size()));
  const std::uint8_t rgba[4] = {toByte(color.r), toByte(color.g), toByte(color.b),
                                toByte(color.a)};
  const auto s = static_cast<float>(scale);
  for (int v = 0; v < count * 4; ++v) {
    float xy[2];
    std::memcpy(xy, quads_.data() + static_cast<std::size_t>(v) * 16, sizeof xy);
    TextVertex vertex;
    vertex.x = x + xy[0] * s;
    vertex.y = y + xy[1] * s;
    std::memcpy(vertex.rgba, rgba, 4);
    vertices_.push_back(vertex);
  }
}

void TextBatch::addRect(float x0, float y0, float x1, float y1, Rgba color) {
  const std::uint8_t rgba[4] = {toByte(color.r), toByte(color.g), toByte(color.b),
                                toByte(color.a)};
  const float xs[4] = {x0, x1, x1, x0};
  const float ys[4] = {y0, y0, y1, y1};
  for (int k = 0; k < 4; ++k) {
    TextVertex vertex;
    vertex.x = xs[k];
    vertex.y = ys[k];
    std::memcpy(vertex.rgba, rgba, 4);
    vertices_.push_back(vertex);
  }
}

}  // namespace pushsim::engine
