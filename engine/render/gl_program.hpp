#pragma once
// Compiling and linking GLSL programs, with the driver's info log in the error.
#include "engine/render/gl_api.hpp"

namespace pushsim::engine {

/// Compiles and links a vertex + fragment program.
/// @param name  used in the error message, e.g. "lit"
/// @throws std::runtime_error with the compile or link log.
GLuint linkProgram(const char* name, const char* vertex_source, const char* fragment_source);

/// Location of a uniform that must exist. @throws std::runtime_error naming it otherwise.
GLint uniformLocation(GLuint program, const char* name);

}  // namespace pushsim::engine
