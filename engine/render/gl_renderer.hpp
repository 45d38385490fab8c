#pragma once
// The one OpenGL 3.3 core renderer of pushsim: draws a Scene into an offscreen target (for
// videos and screenshots, read back as RGB) or into any framebuffer of the current context
// (the GUI's window, with ImGui drawn on top afterwards).
//
// Pipeline per frame, tuned for llvmpipe (software GL on machines without a GPU):
//   Scene -> DrawList (unit-mesh instances) -> FrameGeometry (world-space vertices, CPU)
//   -> one upload -> background: walls and ground (lit per vertex, checker grid, fog;
//      stencil-tagged), flushed so the rasterizer threads start on them, then the sky
//      gradient where they left the stencil clear -- or, while the view of them is the same
//      as in the frames before, that background (colour, depth, stencil) copied from a cache
//      -> closed and open solids and markers (Blinn-Phong per vertex, hemisphere ambient)
//      -> planar shadows: casters flattened onto each receiver plane, multiplied in where
//      the stencil shows that receiver -> translucent footsteps -> hidden parts of markers
//      as ghosts -> text -> readback with the CPU edge filter (or MSAA resolve).
// About ten draw calls per frame, whatever the number of shapes.
#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/render/edge_aa.hpp"
#include "engine/render/image.hpp"
#include "engine/render/scene.hpp"

namespace pushsim::engine {

enum class AntiAliasing {
  None,
  /// Edge filter on the CPU in readRgb() (edge_aa.hpp). renderToFramebuffer() draws aliased.
  EdgeFilter,
  /// 4x multisampling on the GPU, in both paths. On llvmpipe it roughly doubles the frame time.
  Msaa4,
};

struct GlRendererDef {
  AntiAliasing antialiasing = AntiAliasing::EdgeFilter;
  bool shadows = true;  ///< planar shadows of all casters on the ground and on the walls
  int resolve_threads = 2;  ///< threads of the readback conversion and edge filter, >= 1
  /// Keep the walls, the ground and the sky (colour, depth, stencil tags) of a frame whose
  /// view of them did not change since the frame before, and copy them in on the next
  /// frames in place of drawing them again, for as long as that view stays the same (the
  /// fixed Side and Front cameras of videos). The frames are identical to those drawn
  /// without it; the shadows are still drawn onto the copy every frame.
  bool cache_background = true;
};

inline GlRendererDef defaultGlRendererDef() { return {}; }

/// What the last frame drew.
struct RenderStats {
  int draw_calls = 0;  ///< glDraw* calls, all passes
  int instances = 0;   ///< shapes (unit-mesh instances) in the frame
  long vertices = 0;   ///< world-space vertices uploaded
  long triangles = 0;  ///< triangles of the colour pass
  bool background_cached = false;  ///< walls, ground and sky copied from the background cache
};

class GlRenderer {
 public:
  /// Compiles the shaders and uploads the unit primitives.
  /// @pre an OpenGL 3.3+ core context is current on this thread (EglContext, or a GLFW window)
  ///      and stays current for every call, including the destructor.
  /// @throws std::invalid_argument for a bad def, std::runtime_error if a shader or
  ///         framebuffer cannot be created (the message carries the GL info log).
  explicit GlRenderer(const GlRendererDef& def = defaultGlRendererDef());
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Draws `scene` into the renderer's own offscreen target of width x height [px]; read it
  /// with readRgb(). Mesh files are loaded on first use and cached by path.
  /// @throws std::runtime_error naming the mesh file if one is missing or unreadable (nothing
  ///         is drawn then), std::invalid_argument for a non-positive or too large size.
  void render(const Scene& scene, int width, int height);

  /// The last render() as RGB8 with rows top-down, edge-filtered with
  /// AntiAliasing::EdgeFilter. Reuses `image`'s allocation.
  /// @throws std::logic_error if render() was never called.
  void readRgb(ImageRgb8& image);

  /// The last render() read back without the conversion: for resolveRawFrame() on another
  /// thread (FramePipeline). Reuses `raw`'s allocations; resolving it gives readRgb()'s image.
  /// @throws std::logic_error if render() was never called.
  void readRaw(RawFrame& raw);

  /// render() then readRgb() into a new image.
  ImageRgb8 renderImage(const Scene& scene, int width, int height);

  /// Draws `scene` into framebuffer `framebuffer` (0 = the window's default framebuffer) of
  /// width x height [px], e.g. the GUI's window before ImGui draws over it. The frame is
  /// rendered offscreen (with MSAA) and copied, so the target needs no depth buffer or samples.
  /// Leaves `framebuffer` bound, with depth test, blending and culling disabled.
  /// @throws as render().
  void renderToFramebuffer(const Scene& scene, unsigned framebuffer, int width, int height);

  /// Loads a mesh file into the cache now, e.g. to report a bad path before a run starts.
  /// @throws std::runtime_error naming the file if it is missing or unreadable.
  void preloadMesh(const std::string& path);

  const RenderStats& stats() const;
  /// The MSAA samples in use: 0, or 4 (fewer if the driver offers fewer).
  int msaaSamples() const;
  /// The raw frame of the last readRgb(): RGBA8 rows bottom-up, alpha = surface tags
  /// (edge_aa.hpp), e.g. to benchmark resolveFrame on a real frame.
  const std::vector<std::uint8_t>& lastReadback() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushsim::engine
