#include "engine/render/gl_shaders.hpp"

namespace pushsim::engine::shaders {

// llvmpipe runs fragment shaders on the CPU, 4x4 pixels at a time, and evaluates both sides
// of every branch, so lighting is done per vertex and the fragment programs are short and
// branch-free; pow() (exp2 of log2) is replaced by repeated squaring. Lighting is linear:
// colours come in as sRGB and are squared (gamma 2) on the way in, square-rooted on the
// way out.

const char* const kObjectVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_params;
uniform mat4 u_view_proj;
uniform vec3 u_eye_w;
uniform vec3 u_towards_light;
uniform vec3 u_sun;             // linear
uniform vec3 u_sky_ambient;     // linear
uniform vec3 u_ground_ambient;  // linear
out vec4 v_color;               // display space
void main() {
  // Blinn-Phong per vertex (as fixed-function OpenGL and MuJoCo shade): on llvmpipe a small
  // triangle costs a few 4x4 pixel stamps of fragment shading, so the pixels only copy
  vec3 n = a_normal;
  vec3 base = a_color.rgb * a_color.rgb;
  float ndl = max(dot(n, u_towards_light), 0.0);
  vec3 h = normalize(u_towards_light + normalize(u_eye_w - a_position));
  float s = max(dot(n, h), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;  // exponent 32
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.z);
  vec3 color = base * (ambient + u_sun * ndl) + u_sun * (s * a_params.y * min(1.0, 8.0 * ndl));
  v_color = vec4(sqrt(mix(color, base, a_params.x)), a_color.a);
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

const char* const kObjectFragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

const char* const kGhostVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_proj;
uniform float u_alpha;
out vec4 v_color;
void main() {
  v_color = vec4(a_color.rgb, u_alpha);
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

const char* const kReceiverVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 4) in vec3 a_grid;
uniform mat4 u_view_proj;
uniform vec3 u_eye_w;
uniform vec3 u_towards_light;
uniform vec3 u_sun;
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
uniform vec2 u_fog_range;  // [m] start, 1 / (end - start)
out vec2 v_grid;
out float v_fog;
flat out vec3 v_lit;      // display-space colour of the plain face
flat out float v_inv_cell;
void main() {
  // a flat face under a directional light has one diffuse value: light it per vertex, and
  // fog it per vertex too (receivers are split into a grid for that)
  vec3 base = a_color.rgb * a_color.rgb;
  float ndl = max(dot(a_normal, u_towards_light), 0.0);
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * a_normal.z);
  v_lit = sqrt(base * (ambient + u_sun * ndl));
  float fog = clamp((distance(u_eye_w, a_position) - u_fog_range.x) * u_fog_range.y, 0.0, 1.0);
  v_fog = fog * fog * (3.0 - 2.0 * fog);
  v_grid = a_grid.xy;
  v_inv_cell = 1.0 / a_grid.z;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

const char* const kReceiverFragment = R"(#version 330 core
in vec2 v_grid;
in float v_fog;
flat in vec3 v_lit;
flat in float v_inv_cell;
uniform vec3 u_fog_color;  // display space
uniform float u_tag;       // alpha that tells the edge filter which surface this is
out vec4 o_color;
void main() {
  // checker of grid cells with lines on their borders, both faded where a cell gets
  // smaller than a few pixels, so the far ground does not shimmer
  vec2 q = v_grid * v_inv_cell;
  vec2 w = max(fwidth(q), vec2(1e-6));
  float fade = clamp(max(w.x, w.y) * 3.0 - 0.6, 0.0, 1.0);
  vec2 cell = floor(q);
  float parity = fract(0.5 * (cell.x + cell.y)) * 2.0;
  vec2 d = abs(fract(q + 0.5) - 0.5) / w;
  vec2 line = 1.0 - clamp(d - 0.6, 0.0, 1.0);
  float l = max(line.x, line.y) * (1.0 - fade);
  vec3 color = v_lit * mix(mix(1.0, 0.88, parity), 0.94, fade);
  color = mix(color, v_lit * 1.35 + 0.02, 0.6 * l);
  o_color = vec4(mix(color, u_fog_color, v_fog), u_tag);
}
)";

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
uniform vec4 u_plane;            // n, d of the receiver: n . p = d
uniform vec3 u_towards_light;
void main() {
  // slide each vertex on the lit side along the light onto the plane, lifted 1 mm so it
  // wins the depth test against the receiver
  float height = dot(u_plane.xyz, a_position) - u_plane.w;
  vec3 p = a_position;
  if (height > 0.0) p -= u_towards_light * (height / dot(u_plane.xyz, u_towards_light));
  p += u_plane.xyz * 0.001;
  gl_Position = u_view_proj * vec4(p, 1.0);
}
)";

const char* const kShadowFragment = R"(#version 330 core
uniform vec3 u_factor;  // shadowed / lit, display space
out vec4 o_color;
void main() { o_color = vec4(u_factor, 0.75); }  // alpha: the shadowed-surface tag
)";

const char* const kSkyVertex = R"(#version 330 core
layout(location = 0) in vec2 a_grid;  // [0, 1]^2 over the part of the screen above y_bottom
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye_w;
uniform vec3 u_sky_top;      // display space
uniform vec3 u_sky_horizon;  // display space
uniform float u_y_bottom;    // NDC y below which the ground hides the sky
out vec3 v_color;
void main() {
  // the gradient is evaluated on a coarse screen grid and interpolated: the pixels only
  // copy a colour
  vec2 ndc = vec2(2.0 * a_grid.x - 1.0, mix(u_y_bottom, 1.0, a_grid.y));
  vec4 far_w = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  float elevation = normalize(far_w.xyz / far_w.w - u_eye_w).z;
  v_color = elevation >= 0.0 ? mix(u_sky_horizon, u_sky_top, sqrt(elevation)) : u_sky_horizon * 0.92;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color, 0.0); }  // alpha: the sky's tag
)";

const char* const kTextVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec4 a_color;
uniform vec2 u_pixel_to_ndc;  // 2 / width, 2 / height
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = vec4(a_pixel.x * u_pixel_to_ndc.x - 1.0, 1.0 - a_pixel.y * u_pixel_to_ndc.y, 0.0, 1.0);
}
)";

const char* const kTextFragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

}  // namespace pushsim::engine::shaders
