#pragma once
// A headless OpenGL context through EGL, with no window system (no X11, no Wayland, no GLFW).
#include <string>

namespace pushsim::engine {

/// Which EGL platform to use for a headless context.
enum class EglPlatform {
  Auto,         ///< Mesa surfaceless first, then the EGL device platform
  Surfaceless,  ///< EGL_MESA_platform_surfaceless (Mesa llvmpipe or a Mesa GPU driver)
  Device,       ///< EGL_EXT_platform_device (NVIDIA's driver; Mesa also exposes devices)
};

struct EglContextDef {
  EglPlatform platform = EglPlatform::Auto;
  int gl_major = 3;  ///< requested core-profile version; the driver may give a newer one
  int gl_minor = 3;
  /// > 0: give the context a pbuffer of this size [px] as its default framebuffer 0, as a
  /// window would have (tests of GlRenderer::renderToFramebuffer(..., 0, ...) use it)
  int pbuffer_width = 0;
  int pbuffer_height = 0;
};

inline EglContextDef defaultEglContextDef() { return {}; }

/// An OpenGL core-profile context created through EGL and made current on construction.
///
/// Without a pbuffer the context has no default framebuffer: render into framebuffer objects
/// (GlRenderer does). It is current on the constructing thread; call makeCurrent() to move it.
class EglContext {
 public:
  /// Creates the context and makes it current on this thread.
  /// @throws std::runtime_error listing every platform tried and why it failed.
  explicit EglContext(const EglContextDef& def = defaultEglContextDef());
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// @throws std::runtime_error if eglMakeCurrent fails.
  void makeCurrent();

  /// The platform that worked, e.g. "surfaceless" or "device 0 (EGL_MESA_device_software)".
  const std::string& platformName() const { return platform_name_; }
  /// GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& rendererName() const { return renderer_name_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  void* surface_ = nullptr;  // EGLSurface (a 1x1 pbuffer when surfaceless contexts are unsupported)
  std::string platform_name_;
  std::string renderer_name_;
};

}  // namespace pushsim::engine
