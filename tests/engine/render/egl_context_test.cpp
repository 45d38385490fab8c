#include "engine/render/egl_context.hpp"

#include <gtest/gtest.h>

#include "engine/render/gl_api.hpp"

namespace pushsim::engine {
namespace {

void expectCoreContextAtLeast33() {
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(EglContext, AutoGivesACurrentCoreContext) {
  EglContext context;
  EXPECT_FALSE(context.platformName().empty());
  EXPECT_FALSE(context.rendererName().empty());
  expectCoreContextAtLeast33();
  // a framebuffer object is usable without any window surface
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  EXPECT_NE(fbo, 0u);
  glDeleteFramebuffers(1, &fbo);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(EglContext, TwoContextsLiveSideBySide) {
  EglContext a;
  {
    EglContext b;
    expectCoreContextAtLeast33();
  }
  // destroying b must not terminate the display a uses
  a.makeCurrent();
  expectCoreContextAtLeast33();
}

TEST(EglContext, EachPlatformWorksOrSaysWhy) {
  for (EglPlatform platform : {EglPlatform::Surfaceless, EglPlatform::Device}) {
    EglContextDef def;
    def.platform = platform;
    try {
      EglContext context(def);
      expectCoreContextAtLeast33();
    } catch (const std::runtime_error& e) {
      // the error lists what was tried
      const std::string what = e.what();
      EXPECT_NE(what.find(platform == EglPlatform::Surfaceless ? "surfaceless" : "device"),
                std::string::npos)
          << what;
    }
  }
}

TEST(EglContext, RejectsVersionsBelow33) {
  EglContextDef def;
  def.gl_major = 3;
  def.gl_minor = 2;
  EXPECT_THROW(EglContext{def}, std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
