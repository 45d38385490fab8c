#pragma once
// Anti-aliasing on the CPU while the frame is read back: a luma-edge filter in the spirit of
// FXAA (find the edge, walk along it to both ends, blend across it by the position on the
// stair step). On llvmpipe a 4x MSAA resolve costs about as much as the whole frame, and a
// shader post-pass pays for every texture fetch; this pass only works on edge pixels.
#include <cstdint>
#include <vector>

#include "engine/render/image.hpp"

namespace pushsim::engine {

/// A rectangle of pixels, rows counted from the top: [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

/// Converts a bottom-up RGBA8 frame (what glReadPixels returns) to top-down RGB8 in `out`,
/// smoothing jagged edges unless `antialias` is false. Pixels inside `keep_sharp` (text)
/// are copied unfiltered. `luma` is working memory, kept between frames.
///
/// The alpha channel tags surfaces: 255 for solid shapes; any other value for a surface
/// whose shader antialiases its own pattern (the renderer's ground, walls, shadows and sky
/// each have their own). A pixel whose four neighbours carry the same non-255 tag lies
/// inside such a surface and is not filtered, which spares the grid lines.
/// @pre rgba holds width * height * 4 bytes
///
/// `threads` bands of rows are processed in parallel (the result does not depend on it):
/// while the frame is read back the GL worker threads are idle, so this uses their cores.
void resolveFrame(const std::uint8_t* rgba, int width, int height, bool antialias,
                  const std::vector<PixelRect>& keep_sharp, ImageRgb8& out,
                  std::vector<std::uint8_t>& luma, int threads = 1);

/// A frame read back but not yet converted, owning everything resolveFrame() needs, so that
/// the conversion can run on another thread while the next frame renders (frame_pipeline.hpp).
struct RawFrame {
  std::vector<std::uint8_t> rgba;    // bottom-up RGBA8, alpha = surface tags
  int width = 0;
  int height = 0;
  bool antialias = false;
  std::vector<PixelRect> keep_sharp;  // text rectangles, rows from the top
};

/// resolveFrame() of a RawFrame.
inline void resolveRawFrame(const RawFrame& raw, ImageRgb8& out, std::vector<std::uint8_t>& luma,
                            int threads = 1) {
  resolveFrame(raw.rgba.data(), raw.width, raw.height, raw.antialias, raw.keep_sharp, out, luma,
               threads);
}

}  // namespace pushsim::engine
