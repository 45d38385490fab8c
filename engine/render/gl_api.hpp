#pragma once
// The OpenGL 3.3 core API as used by the renderer.
//
// Functions are called through libOpenGL (glvnd), which exports every core entry point and
// dispatches to whichever context is current: an EGL context headless, a GLFW/GLX context
// in the GUI. No loader library (GLEW/GLAD) is needed for core-profile functions.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
