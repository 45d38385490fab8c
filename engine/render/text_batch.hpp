#pragma once
// Screen-space text and rectangles as coloured quads, from stb_easy_font's built-in bitmap
// font: no font file and no texture, so the headless binary needs nothing beyond libstb.
#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/render/scene.hpp"

namespace pushsim::engine {

/// A 2D vertex in pixels from the top-left corner of the frame (x right, y down).
struct TextVertex {
  float x = 0.0f;
  float y = 0.0f;
  std::uint8_t rgba[4] = {255, 255, 255, 255};
};

/// Quads (4 vertices each) for one frame's text, in drawing order.
/// Reused between frames: clear() keeps the allocations.
class TextBatch {
 public:
  void clear() { vertices_.clear(); }

  /// Draws `text` with its top-left corner at (x, y) [px]; one font unit is `scale` px.
  /// Characters outside printable ASCII are drawn as '?'. A dark drop shadow keeps it
  /// readable on any background.
  void addText(float x, float y, std::string_view text, Rgba color, int scale);
  /// A filled rectangle from (x0, y0) to (x1, y1) [px].
  void addRect(float x0, float y0, float x1, float y1, Rgba color);

  /// Width of `text` [px] at `scale`.
  static int textWidth(std::string_view text, int scale);
  /// Distance between two lines of text [px] at `scale`.
  static int lineHeight(int scale) { return 12 * scale; }
  /// Height of capitals above the baseline-ish bottom of a line [px] at `scale`.
  static int glyphHeight(int scale) { return 8 * scale; }
  /// The font scale for a frame `height` px tall: 2 at 720p, 3 at 1080p.
  static int autoScale(int height);

  const std::vector<TextVertex>& vertices() const { return vertices_; }
  std::size_t quadCount() const { return vertices_.size() / 4; }

 private:
  void addGlyphQuads(float x, float y, std::string_view text, Rgba color, int scale);

  std::vector<TextVertex> vertices_;
  std::vector<char> text_;   // NUL-terminated, sanitised copy for stb_easy_font
  std::vector<char> quads_;  // stb_easy_font's output
};

}  // namespace pushsim::engine
