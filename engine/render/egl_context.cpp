#include "engine/render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/render/gl_api.hpp"

namespace pushsim::engine {
namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(code));
      return buf;
    }
  }
}

bool hasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  std::size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const bool starts = pos == 0 || all[pos - 1] == ' ';
    const std::size_t end = pos + name.size();
    const bool ends = end == all.size() || all[end] == ' ';
    if (starts && ends) return true;
    pos = end;
  }
  return false;
}

// eglTerminate tears down every context on a display, and EGL hands out the same display
// for the same platform arguments, so two EglContext objects would break each other.
// Count the users of each display and terminate it with the last one.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

void acquireDisplay(EGLDisplay display) {
  std::lock_guard lock(g_display_mutex);
  ++g_display_users[display];
}

void releaseDisplay(EGLDisplay display) {
  std::lock_guard lock(g_display_mutex);
  auto it = g_display_users.find(display);
  if (it == g_display_users.end()) return;
  if (--it->second == 0) {
    g_display_users.erase(it);
    eglTerminate(display);
  }
}

struct Created {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  std::string renderer;
};

// initializes `display` and creates a current core-profile context on it; on failure
// returns the reason and leaves nothing behind
std::string tryDisplay(EGLDisplay display, const EglContextDef& def, Created& out) {
  if (display == EGL_NO_DISPLAY) return "no display (" + eglErrorName(eglGetError()) + ")";
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    return "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
  }
  acquireDisplay(display);
  auto fail = [&](const std::string& why) {
    releaseDisplay(display);
    return why;
  };
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    return fail("eglBindAPI(EGL_OPENGL_API) failed (" + eglErrorName(eglGetError()) + ")");
  }

  // rendering goes to framebuffer objects, so the config only has to support desktop GL
  // (and a pbuffer, for drivers without surfaceless contexts)
  const char* display_extensions = eglQueryString(display, EGL_EXTENSIONS);
  const bool want_pbuffer = def.pbuffer_width > 0 && def.pbuffer_height > 0;
  const bool surfaceless_ok = hasExtension(display_extensions, "EGL_KHR_surfaceless_context") && !want_pbuffer;
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  for (EGLint surface_bits : {EGLint{EGL_PBUFFER_BIT}, EGLint{0}}) {
    if (surface_bits == 0 && !surfaceless_ok) break;
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, surface_bits,
                              EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                              EGL_ALPHA_SIZE, 8, EGL_NONE};
    if (eglChooseConfig(display, attribs, &config, 1, &num_configs) == EGL_TRUE && num_configs > 0) {
      break;
    }
    num_configs = 0;
  }
  if (num_configs == 0) return fail("no EGL config supports desktop OpenGL");

  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, def.gl_major,
                                    EGL_CONTEXT_MINOR_VERSION, def.gl_minor,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    return fail("eglCreateContext(OpenGL " + std::to_string(def.gl_major) + "." +
                std::to_string(def.gl_minor) + " core) failed (" + eglErrorName(eglGetError()) +
                ")");
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless_ok) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, want_pbuffer ? def.pbuffer_width : 1, EGL_HEIGHT,
                                      want_pbuffer ? def.pbuffer_height : 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
    if (surface == EGL_NO_SURFACE) {
      eglDestroyContext(display, context);
      return fail("eglCreatePbufferSurface failed (" + eglErrorName(eglGetError()) + ")");
    }
  }
  if (eglMakeCurrent(display, surface, surface, context) != EGL_TRUE) {
    const std::string why = eglErrorName(eglGetError());
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
    return fail("eglMakeCurrent failed (" + why + ")");
  }
  GLint gl_major = 0;
  GLint gl_minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &gl_major);
  glGetIntegerv(GL_MINOR_VERSION, &gl_minor);
  if (gl_major * 10 + gl_minor < def.gl_major * 10 + def.gl_minor) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
    return fail("context has OpenGL " + std::to_string(gl_major) + "." + std::to_string(gl_minor));
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  out.display = display;
  out.context = context;
  out.surface = surface;
  out.renderer = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
  return {};
}

}  // namespace

EglContext::EglContext(const EglContextDef& def) {
  if (def.gl_major < 3 || (def.gl_major == 3 && def.gl_minor < 3)) {
    throw std::invalid_argument("EglContextDef: OpenGL " + std::to_string(def.gl_major) + "." +
                                std::to_string(def.gl_minor) + " requested, need 3.3 or newer");
  }
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::vector<std::string> tried;
  Created created;

  const bool want_surfaceless =
      def.platform == EglPlatform::Auto || def.platform == EglPlatform::Surfaceless;
  const bool want_device = def.platform == EglPlatform::Auto || def.platform == EglPlatform::Device;

  if (want_surfaceless) {
    std::string why;
    if (!hasExtension(client_extensions, "EGL_MESA_platform_surfaceless")) {
      why = "EGL_MESA_platform_surfaceless not offered by libEGL";
    } else if (get_platform_display == nullptr) {
      why = "eglGetPlatformDisplayEXT not available";
    } else {
      why = tryDisplay(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                            nullptr),
                       def, created);
      if (why.empty()) platform_name_ = "surfaceless";
    }
    if (!why.empty()) tried.push_back("surfaceless: " + why);
  }

  if (created.context == EGL_NO_CONTEXT && want_device) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
        eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!hasExtension(client_extensions, "EGL_EXT_platform_device")) {
      tried.push_back("device: EGL_EXT_platform_device not offered by libEGL");
    } else if (get_platform_display == nullptr || query_devices == nullptr) {
      tried.push_back("device: eglGetPlatformDisplayEXT/eglQueryDevicesEXT not available");
    } else {
      EGLint count = 0;
      EGLDeviceEXT devices[16];
      if (query_devices(16, devices, &count) != EGL_TRUE || count == 0) {
        tried.push_back("device: eglQueryDevicesEXT found no device");
      }
      for (EGLint i = 0; i < count && created.context == EGL_NO_CONTEXT; ++i) {
        std::string label = "device " + std::to_string(i);
        if (query_device_string != nullptr) {
          const char* ext = query_device_string(devices[i], EGL_EXTENSIONS);
          if (ext != nullptr && *ext != '\0') label += " (" + std::string(ext) + ")";
        }
        const std::string why =
            tryDisplay(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), def,
                       created);
        if (why.empty()) {
          platform_name_ = label;
        } else {
          tried.push_back(label + ": " + why);
        }
      }
    }
  }

  if (created.context == EGL_NO_CONTEXT) {
    std::string message = "cannot create a headless OpenGL " + std::to_string(def.gl_major) + "." +
                          std::to_string(def.gl_minor) + " core context through EGL; tried:";
    for (const std::string& t : tried) message += "\n  - " + t;
    message +=
        "\n(on Debian install libegl-mesa0 and libgl1-mesa-dri for Mesa's surfaceless "
        "platform, or the NVIDIA driver's EGL for the device platform)";
    throw std::runtime_error(message);
  }
  display_ = created.display;
  context_ = created.context;
  surface_ = created.surface;
  renderer_name_ = created.renderer;
}

EglContext::~EglContext() {
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  eglDestroyContext(display_, context_);
  releaseDisplay(display_);
}

void EglContext::makeCurrent() {
  if (eglMakeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
    throw std::runtime_error("eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")");
  }
}

}  // namespace pushsim::engine
