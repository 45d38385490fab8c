#include "engine/render/gl_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "engine/render/camera.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/edge_aa.hpp"
#include "engine/render/frame_geometry.hpp"
#include "engine/render/gl_api.hpp"
#include "engine/render/gl_program.hpp"
#include "engine/render/gl_shaders.hpp"
#include "engine/render/mesh_library.hpp"
#include "engine/render/text_batch.hpp"

namespace pushsim::engine {
namespace {

// a colour + depth/stencil framebuffer, multisampled when samples > 1
struct Target {
  GLuint fbo = 0;
  GLuint color = 0;
  GLuint depth = 0;
  int width = 0;
  int height = 0;
};

constexpr int kSkyColumns = 16;
constexpr int kSkyRows = 12;
constexpr float kGhostAlpha = 0.35f;

Eigen::Vector3f linear(Rgba c) { return Eigen::Vector3f(c.r * c.r, c.g * c.g, c.b * c.b); }

void setVec3(GLint location, const Eigen::Vector3f& v) { glUniform3f(location, v.x(), v.y(), v.z()); }

void setMat4(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();  // column-major, as GL expects
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

const void* indexOffset(std::uint32_t first) {
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t));
}

// the uniforms of the lit programs that share the lighting model
struct LightUniforms {
  GLint view_proj = -1, eye = -1, towards_light = -1, sun = -1, sky_ambient = -1, ground_ambient = -1;
};

LightUniforms lightUniforms(GLuint program, bool has_eye) {
  LightUniforms u;
  u.view_proj = uniformLocation(program, "u_view_proj");
  u.eye = has_eye ? uniformLocation(program, "u_eye_w") : -1;
  u.towards_light = uniformLocation(program, "u_towards_light");
  u.sun = uniformLocation(program, "u_sun");
  u.sky_ambient = uniformLocation(program, "u_sky_ambient");
  u.ground_ambient = uniformLocation(program, "u_ground_ambient");
  return u;
}

// the lighting model's terms, shared by the shaders and the shadow factors
struct Lighting {
  Eigen::Vector3f towards_light;
  Eigen::Vector3f sun;
  Eigen::Vector3f sky_ambient;
  Eigen::Vector3f ground_ambient;

  Eigen::Vector3f ambient(const Eigen::Vector3f& n) const {
    const float t = 0.5f + 0.5f * n.z();
    return ground_ambient + t * (sky_ambient - ground_ambient);
  }
};

Lighting lightingOf(const Scene& scene) {
  Lighting l;
  l.towards_light = scene.light.towards_light_W.normalized().cast<float>();
  l.sun = linear(scene.light.color) * scene.light.intensity;
  const Eigen::Vector3f sky = linear(scene.sky_top);
  const Eigen::Vector3f horizon = linear(scene.sky_horizon);
  l.sky_ambient = scene.light.ambient * 1.6f * (0.5f * sky + 0.5f * horizon);
  l.ground_ambient = scene.light.ambient * 0.55f * horizon;
  return l;
}

void setLight(const LightUniforms& u, const Lighting& l, const Eigen::Matrix4d& view_proj,
              const Eigen::Vector3f& eye) {
  setMat4(u.view_proj, view_proj);
  if (u.eye >= 0) setVec3(u.eye, eye);
  setVec3(u.towards_light, l.towards_light);
  setVec3(u.sun, l.sun);
  setVec3(u.sky_ambient, l.sky_ambient);
  setVec3(u.ground_ambient, l.ground_ambient);
}

// NDC height of the horizon, less a margin: below it the ground (or the clear colour, the
// sky's below-horizon shade) fills the frame, so the sky pass skips those rows. With the
// camera's up along z the horizon is a horizontal line; -1 when it is not in view.
float skyBottom(const Camera& camera, const Eigen::Matrix4d& view_proj) {
  const Eigen::Vector3d forward = camera.p_WTarget - camera.p_WEye;
  const Eigen::Vector2d level = forward.head<2>();
  if (level.norm() < 1e-6 * forward.norm() || (camera.up_W - Eigen::Vector3d::UnitZ()).norm() > 1e-9) {
    return -1.0f;
  }
  const Eigen::Vector3d far_point =
      camera.p_WEye + 0.9 * camera.z_far * Eigen::Vector3d(level.x(), level.y(), 0.0).normalized();
  const Eigen::Vector4d clip = view_proj * far_point.homogeneous();
  if (clip.w() <= 0.0) return -1.0f;
  return static_cast<float>(std::clamp(clip.y() / clip.w() - 0.08, -1.0, 1.0));
}

template <typename T>
void appendBytes(std::vector<std::uint8_t>& key, const T* data, std::size_t count) {
  const std::size_t size = key.size();
  key.resize(size + count * sizeof(T));
  std::memcpy(key.data() + size, data, count * sizeof(T));
}

template <typename T>
void appendValue(std::vector<std::uint8_t>& key, const T& value) {
  appendBytes(key, &value, 1);
}

// fog of the receivers [m]: start and 1 / (end - start)
Eigen::Vector2f fogRange(const DrawList& list) {
  float ground_extent = 40.0f;
  if (!list.ground.empty()) {
    const Eigen::Vector3f size = list.ground.front().M_WL.leftCols<3>().colwise().norm().transpose();
    ground_extent = std::max(1.0f, std::min(size.x(), size.y()));
  }
  // the fog hides the ground's far edge, which lies half the extent from its centre
  const float fog_start = 0.15f * ground_extent;
  const float fog_end = 0.45f * ground_extent;
  return Eigen::Vector2f(fog_start, 1.0f / (fog_end - fog_start));
}

}  // namespace

struct GlRenderer::Impl {
  GlRendererDef def;
  int samples = 0;
  RenderStats stats;

  GLuint object_program = 0;
  GLuint ghost_program = 0;
  GLuint receiver_program = 0;
  GLuint shadow_program = 0;
  GLuint sky_program = 0;
  GLuint text_program = 0;
  LightUniforms u_object, u_receiver;
  GLint u_ghost_view_proj = -1, u_ghost_alpha = -1;
  GLint u_receiver_eye = -1, u_fog_color = -1, u_fog_range = -1, u_receiver_tag = -1;
  GLint u_shadow_view_proj = -1, u_shadow_plane = -1, u_shadow_light = -1, u_shadow_factor = -1;
  GLint u_sky_inverse = -1, u_sky_eye = -1, u_sky_top = -1, u_sky_horizon = -1, u_sky_bottom = -1;
  GLint u_text_scale = -1;

  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  std::size_t vbo_capacity = 0;  // [bytes]
  std::size_t ibo_capacity = 0;  // [bytes]
  GLuint sky_vao = 0, sky_vbo = 0, sky_ibo = 0;
  GLsizei sky_index_count = 0;
  GLuint text_vao = 0, text_vbo = 0, text_ibo = 0;
  std::size_t text_vertex_capacity = 0;
  std::size_t text_quad_capacity = 0;

  Target msaa;     // only with samples > 1
  Target resolve;  // single-sampled; read back and copied from
  bool has_frame = false;

  // the background cache (GlRendererDef::cache_background): the receivers and the sky of
  // a frame, and everything their pixels depend on as bytes
  Target background;
  bool background_valid = false;
  std::vector<std::uint8_t> background_key;  // of the cached pixels
  std::vector<std::uint8_t> previous_key;    // of the frame before
  std::vector<std::uint8_t> key;             // of this frame

  // per-frame working memory, kept between frames
  MeshLibrary meshes;
  DrawList list;
  FrameGeometry geometry;
  TextBatch text_batch;
  std::vector<PixelRect> text_rects;
  std::vector<std::uint8_t> readback;
  std::vector<std::uint8_t> luma;

  explicit Impl(const GlRendererDef& d);
  ~Impl();
  void ensureTarget(Target& target, int width, int height, int target_samples);
  void upload();
  void draw(IndexRange range);
  void buildText(const Scene& scene, int width, int height);
  void drawText(int width, int height);
  void drawSolids(const Lighting& lighting, const Eigen::Matrix4d& view_proj, const Eigen::Vector3f& eye);
  void drawReceivers(const Scene& scene, const Lighting& lighting, const Eigen::Matrix4d& view_proj,
                     const Eigen::Vector3f& eye);
  void drawShadows(const Lighting& lighting, const Eigen::Matrix4d& view_proj);
  void drawSky(const Scene& scene, const Eigen::Matrix4d& view_proj, const Eigen::Vector3f& eye);
  void drawTranslucent(const Eigen::Matrix4d& view_proj);
  void buildBackgroundKey(const Scene& scene, int width, int height, const Eigen::Matrix4d& view_proj,
                          const Lighting& lighting);
  void copyFramebuffer(GLuint from, GLuint to, int width, int height);
  void renderFrame(const Scene& scene, int width, int height);
};

GlRenderer::Impl::Impl(const GlRendererDef& d) : def(d) {
  if (def.resolve_threads < 1) throw std::invalid_argument("GlRendererDef.resolve_threads must be >= 1");
  if (def.antialiasing == AntiAliasing::Msaa4) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(4, static_cast<int>(max_samples));
    if (samples < 2) samples = 0;
  }
  object_program = linkProgram("object", shaders::kObjectVertex, shaders::kObjectFragment);
  ghost_program = linkProgram("ghost", shaders::kGhostVertex, shaders::kObjectFragment);
  receiver_program = linkProgram("receiver", shaders::kReceiverVertex, shaders::kReceiverFragment);
  shadow_program = linkProgram("shadow", shaders::kShadowVertex, shaders::kShadowFragment);
  sky_program = linkProgram("sky", shaders::kSkyVertex, shaders::kSkyFragment);
  text_program = linkProgram("text", shaders::kTextVertex, shaders::kTextFragment);
  u_object = lightUniforms(object_program, true);
  u_receiver = lightUniforms(receiver_program, false);
  u_receiver_eye = uniformLocation(receiver_program, "u_eye_w");
  u_fog_color = uniformLocation(receiver_program, "u_fog_color");
  u_fog_range = uniformLocation(receiver_program, "u_fog_range");
  u_receiver_tag = uniformLocation(receiver_program, "u_tag");
  u_ghost_view_proj = uniformLocation(ghost_program, "u_view_proj");
  u_ghost_alpha = uniformLocation(ghost_program, "u_alpha");
  u_shadow_view_proj = uniformLocation(shadow_program, "u_view_proj");
  u_shadow_plane = uniformLocation(shadow_program, "u_plane");
  u_shadow_light = uniformLocation(shadow_program, "u_towards_light");
  u_shadow_factor = uniformLocation(shadow_program, "u_factor");
  u_sky_inverse = uniformLocation(sky_program, "u_inverse_view_proj");
  u_sky_eye = uniformLocation(sky_program, "u_eye_w");
  u_sky_top = uniformLocation(sky_program, "u_sky_top");
  u_sky_horizon = uniformLocation(sky_program, "u_sky_horizon");
  u_sky_bottom = uniformLocation(sky_program, "u_y_bottom");
  u_text_scale = uniformLocation(text_program, "u_pixel_to_ndc");

  // the frame's vertex stream: one buffer, one layout for every geometry program
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &ibo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  const auto stride = static_cast<GLsizei>(sizeof(WorldVertex));
  auto attribute = [&](int location, GLint size, GLenum type, GLboolean normalized, std::size_t offset) {
    glEnableVertexAttribArray(static_cast<GLuint>(location));
    glVertexAttribPointer(static_cast<GLuint>(location), size, type, normalized, stride,
                          reinterpret_cast<const void*>(offset));
  };
  attribute(shaders::kPosition, 3, GL_FLOAT, GL_FALSE, offsetof(WorldVertex, position));
  attribute(shaders::kNormal, 3, GL_FLOAT, GL_FALSE, offsetof(WorldVertex, normal));
  attribute(shaders::kColor, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(WorldVertex, color));
  attribute(shaders::kParams, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(WorldVertex, params));
  attribute(shaders::kGrid, 3, GL_FLOAT, GL_FALSE, offsetof(WorldVertex, grid));

  // the sky: a coarse grid over the screen, at the far plane
  std::vector<float> sky_vertices;
  for (int j = 0; j <= kSkyRows; ++j) {
    for (int i = 0; i <= kSkyColumns; ++i) {
      sky_vertices.push_back(static_cast<float>(i) / kSkyColumns);
      sky_vertices.push_back(static_cast<float>(j) / kSkyRows);
    }
  }
  std::vector<std::uint32_t> sky_indices;
  for (int j = 0; j < kSkyRows; ++j) {
    for (int i = 0; i < kSkyColumns; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (kSkyColumns + 1) + i);
      const auto b = a + static_cast<std::uint32_t>(kSkyColumns + 1);
      sky_indices.insert(sky_indices.end(), {a, a + 1, b + 1, a, b + 1, b});
    }
  }
  sky_index_count = static_cast<GLsizei>(sky_indices.size());
  glGenVertexArrays(1, &sky_vao);
  glGenBuffers(1, &sky_vbo);
  glGenBuffers(1, &sky_ibo);
  glBindVertexArray(sky_vao);
  glBindBuffer(GL_ARRAY_BUFFER, sky_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sky_vertices.size() * sizeof(float)),
               sky_vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sky_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(sky_indices.size() * sizeof(std::uint32_t)),
               sky_indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

  glGenVertexArrays(1, &text_vao);
  glGenBuffers(1, &text_vbo);
  glGenBuffers(1, &text_ibo);
  glBindVertexArray(text_vao);
  glBindBuffer(GL_ARRAY_BUFFER, text_vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, text_ibo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                        reinterpret_cast<const void*>(offsetof(TextVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(TextVertex),
                        reinterpret_cast<const void*>(offsetof(TextVertex, rgba)));
  glBindVertexArray(0);
}

GlRenderer::Impl::~Impl() {
  for (Target* target : {&msaa, &resolve, &background}) {
    glDeleteFramebuffers(1, &target->fbo);
    glDeleteRenderbuffers(1, &target->color);
    glDeleteRenderbuffers(1, &target->depth);
  }
  for (GLuint* buffer : {&vbo, &ibo, &sky_vbo, &sky_ibo, &text_vbo, &text_ibo}) {
    glDeleteBuffers(1, buffer);
  }
  for (GLuint* array : {&vao, &sky_vao, &text_vao}) glDeleteVertexArrays(1, array);
  for (GLuint program : {object_program, ghost_program, receiver_program, shadow_program,
                         sky_program, text_program}) {
    glDeleteProgram(program);
  }
}

void GlRenderer::Impl::ensureTarget(Target& target, int width, int height, int target_samples) {
  if (target.fbo != 0 && target.width == width && target.height == height) return;
  if (target.fbo == 0) {
    glGenFramebuffers(1, &target.fbo);
    glGenRenderbuffers(1, &target.color);
    glGenRenderbuffers(1, &target.depth);
  }
  target.width = width;
  target.height = height;
  const GLenum formats[2] = {GL_RGBA8, GL_DEPTH24_STENCIL8};
  const GLuint buffers[2] = {target.color, target.depth};
  for (int k = 0; k < 2; ++k) {
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[k]);
    if (target_samples > 1) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, target_samples, formats[k], width, height);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, formats[k], width, height);
    }
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, target.depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("GlRenderer: " + std::to_string(width) + "x" + std::to_string(height) +
                             " framebuffer with " + std::to_string(target_samples) +
                             " samples is incomplete (status " + std::to_string(status) + ")");
  }
}

// one upload per frame into buffers that only grow
void GlRenderer::Impl::upload() {
  glBindVertexArray(vao);
  const std::size_t vertex_bytes = geometry.vertices.size() * sizeof(WorldVertex);
  const std::size_t index_bytes = geometry.indices.size() * sizeof(std::uint32_t);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  if (vertex_bytes > vbo_capacity) {
    vbo_capacity = std::max<std::size_t>(2 * vertex_bytes, 1 << 16);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  if (vertex_bytes > 0) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertex_bytes), geometry.vertices.data());
  }
  if (index_bytes > ibo_capacity) {
    ibo_capacity = std::max<std::size_t>(2 * index_bytes, 1 << 16);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(ibo_capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  if (index_bytes > 0) {
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(index_bytes), geometry.indices.data());
  }
}

void GlRenderer::Impl::draw(IndexRange range) {
  if (range.count == 0) return;
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(range.count), GL_UNSIGNED_INT, indexOffset(range.first));
  ++stats.draw_calls;
}

void GlRenderer::Impl::buildText(const Scene& scene, int width, int height) {
  text_batch.clear();
  text_rects.clear();
  const SceneStyle& style = scene.style;
  const int s = style.text_scale > 0 ? style.text_scale : TextBatch::autoScale(height);
  const float pad = 3.0f * static_cast<float>(s);
  auto keep_sharp = [&](float x0, float y0, float x1, float y1) {
    text_rects.push_back(PixelRect{static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                                   static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1});
  };
  for (const DrawLabel& label : list.labels) {
    const auto pixel = projectToPixel(scene.camera, width, height, label.p_W);
    if (!pixel) continue;
    const float w = static_cast<float>(TextBatch::textWidth(label.text, s));
    const float h = static_cast<float>(TextBatch::glyphHeight(s));
    // beside the anchor, kept inside the frame
    float x = static_cast<float>(pixel->x()) + 4.0f * static_cast<float>(s);
    float y = static_cast<float>(pixel->y()) - 0.5f * h;
    x = std::clamp(x, 2.0f * pad, std::max(2.0f * pad, static_cast<float>(width) - w - pad));
    y = std::clamp(y, pad, std::max(pad, static_cast<float>(height) - h - pad));
    // a dark panel with a bar in the arrow's colour ties the label to its arrow
    const float bar = static_cast<float>(2 * s);
    text_batch.addRect(x - pad - bar, y - pad, x + w + pad, y + h + pad, style.text_panel);
    text_batch.addRect(x - pad - bar, y - pad, x - pad, y + h + pad, label.color);
    text_batch.addText(x, y, label.text, style.text, s);
    keep_sharp(x - pad - bar, y - pad, x + w + pad, y + h + pad);
  }
  if (!scene.overlay_lines.empty()) {
    const float margin = 6.0f * static_cast<float>(s);
    float widest = 0.0f;
    for (const std::string& line : scene.overlay_lines) {
      widest = std::max(widest, static_cast<float>(TextBatch::textWidth(line, s)));
    }
    const float line_height = static_cast<float>(TextBatch::lineHeight(s));
    const float n = static_cast<float>(scene.overlay_lines.size());
    const float bottom = margin + 2.0f * pad + (n - 1.0f) * line_height +
                         static_cast<float>(TextBatch::glyphHeight(s));
    text_batch.addRect(margin, margin, margin + widest + 2.0f * pad, bottom, style.text_panel);
    keep_sharp(margin, margin, margin + widest + 2.0f * pad, bottom);
    float y = margin + pad;
    for (const std::string& line : scene.overlay_lines) {
      text_batch.addText(margin + pad, y, line, style.text, s);
      y += line_height;
    }
  }
}

void GlRenderer::Impl::drawText(int width, int height) {
  const std::vector<TextVertex>& vertices = text_batch.vertices();
  if (vertices.empty()) return;
  const std::size_t quads = text_batch.quadCount();
  glBindVertexArray(text_vao);
  glBindBuffer(GL_ARRAY_BUFFER, text_vbo);
  if (vertices.size() > text_vertex_capacity) {
    text_vertex_capacity = vertices.size() * 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(text_vertex_capacity * sizeof(TextVertex)),
                 nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices.size() * sizeof(TextVertex)),
                  vertices.data());
  if (quads > text_quad_capacity) {
    // the quad index pattern never changes, so it is only regenerated when it grows
    text_quad_capacity = quads * 2;
    std::vector<std::uint32_t> indices;
    indices.reserve(text_quad_capacity * 6);
    for (std::uint32_t q = 0; q < text_quad_capacity; ++q) {
      const std::uint32_t v = 4 * q;
      indices.insert(indices.end(), {v, v + 1, v + 2, v, v + 2, v + 3});
    }
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
  }
  glUseProgram(text_program);
  glUniform2f(u_text_scale, 2.0f / static_cast<float>(width), 2.0f / static_cast<float>(height));
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(quads * 6), GL_UNSIGNED_INT, nullptr);
  ++stats.draw_calls;
}

// solids and markers, over the receivers: they stand above the ground (which wrote no
// depth) and test against the walls; where they are drawn the receiver tag is cleared, so
// no shadow darkens them
void GlRenderer::Impl::drawSolids(const Lighting& lighting, const Eigen::Matrix4d& view_proj,
                                  const Eigen::Vector3f& eye) {
  glBindVertexArray(vao);
  glUseProgram(object_program);
  setLight(u_object, lighting, view_proj, eye);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // in a few pieces, each flushed: llvmpipe's rasterizer threads start on the first pieces
  // while this thread transforms and bins the next ones (with the background cache nothing
  // else is queued before the solids)
  constexpr std::uint32_t kPieces = 3;
  const std::uint32_t triangles = geometry.closed.count / 3;
  for (std::uint32_t i = 0; i < kPieces; ++i) {
    const std::uint32_t t0 = triangles * i / kPieces;
    const std::uint32_t t1 = triangles * (i + 1) / kPieces;
    draw(IndexRange{geometry.closed.first + 3 * t0, 3 * (t1 - t0)});
    if (i + 1 < kPieces) glFlush();
  }
  draw(geometry.xray);
  glDisable(GL_CULL_FACE);
  draw(geometry.open);
  glFlush();
}

// walls, then the ground, each tagging its visible pixels in the stencil buffer
// (frame_geometry.hpp) and, for the edge filter, in the alpha channel (edge_aa.hpp):
// solids 1, walls 0.5, ground 0.25, shadowed receivers 0.75, sky 0
void GlRenderer::Impl::drawReceivers(const Scene& scene, const Lighting& lighting,
                                     const Eigen::Matrix4d& view_proj, const Eigen::Vector3f& eye) {
  glUseProgram(receiver_program);
  setLight(u_receiver, lighting, view_proj, eye);
  setVec3(u_receiver_eye, eye);
  // far ground fades into the sky's below-horizon shade
  setVec3(u_fog_color, 0.92f * Eigen::Vector3f(scene.sky_horizon.r, scene.sky_horizon.g, scene.sky_horizon.b));
  const Eigen::Vector2f fog = fogRange(list);
  glUniform2f(u_fog_range, fog.x(), fog.y());
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_CULL_FACE);
  glUniform1f(u_receiver_tag, 0.5f);
  for (std::size_t i = 0; i < geometry.wall_ranges.size(); ++i) {
    const int tag = i < static_cast<std::size_t>(kMaxShadowedWalls) ? wallStencil(static_cast<int>(i)) : 255;
    glStencilFunc(GL_ALWAYS, tag, 0xFF);
    draw(geometry.wall_ranges[i]);
  }
  // the ground is the farthest surface: nothing needs its depth (solids stand above it,
  // the sky tests the stencil), and on llvmpipe a depth write costs more than the shading
  glUniform1f(u_receiver_tag, 0.25f);
  glStencilFunc(GL_ALWAYS, kGroundStencil, 0xFF);
  glDepthMask(GL_FALSE);
  draw(geometry.ground);
  // on a software rasterizer the worker threads start filling the receivers, the biggest
  // part of the frame, while this thread goes on with the solids
  glFlush();
}

// planar shadows: each receiver darkens, once, the pixels it owns under its casters
void GlRenderer::Impl::drawShadows(const Lighting& lighting, const Eigen::Matrix4d& view_proj) {
  if (geometry.receivers.empty()) return;
  glUseProgram(shadow_program);
  setMat4(u_shadow_view_proj, view_proj);
  setVec3(u_shadow_light, lighting.towards_light);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ONE, GL_ZERO);
  // a shadowed pixel's tag goes up by one, so an overlapping caster fails the test
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  for (const ShadowReceiver& receiver : geometry.receivers) {
    glStencilFunc(GL_EQUAL, receiver.stencil, 0xFF);
    glUniform4f(u_shadow_plane, receiver.n_W.x(), receiver.n_W.y(), receiver.n_W.z(), receiver.d);
    // shadowed / lit for this face, in display space (the face's colour cancels)
    const Eigen::Vector3f ambient = lighting.ambient(receiver.n_W);
    const float ndl = std::max(0.0f, receiver.n_W.dot(lighting.towards_light));
    const Eigen::Vector3f lit = ambient + lighting.sun * ndl;
    setVec3(u_shadow_factor, ambient.cwiseQuotient(lit.cwiseMax(Eigen::Vector3f::Constant(1e-6f))).cwiseSqrt());
    // flattened along the light, a closed solid's far side lands under its near side, and
    // seen from the lit side of the plane the near side stays counter-clockwise
    glEnable(GL_CULL_FACE);
    draw(receiver.closed);
    glDisable(GL_CULL_FACE);
    draw(receiver.open);
  }
  glDisable(GL_BLEND);
}

// the sky where no receiver was drawn (stencil 0), at depth 1; before the solids, which
// replace its pixels where they cover it
void GlRenderer::Impl::drawSky(const Scene& scene, const Eigen::Matrix4d& view_proj, const Eigen::Vector3f& eye) {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glUseProgram(sky_program);
  setMat4(u_sky_inverse, view_proj.inverse());
  setVec3(u_sky_eye, eye);
  glUniform3f(u_sky_top, scene.sky_top.r, scene.sky_top.g, scene.sky_top.b);
  glUniform3f(u_sky_horizon, scene.sky_horizon.r, scene.sky_horizon.g, scene.sky_horizon.b);
  glUniform1f(u_sky_bottom, skyBottom(scene.camera, view_proj));
  glBindVertexArray(sky_vao);
  glDrawElements(GL_TRIANGLES, sky_index_count, GL_UNSIGNED_INT, nullptr);
  ++stats.draw_calls;
  glDisable(GL_STENCIL_TEST);
}

// translucent shapes, then the hidden parts of markers as ghosts
void GlRenderer::Impl::drawTranslucent(const Eigen::Matrix4d& view_proj) {
  glBindVertexArray(vao);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(object_program);
  draw(geometry.transparent);
  glEnable(GL_CULL_FACE);
  glUseProgram(ghost_program);
  setMat4(u_ghost_view_proj, view_proj);
  glUniform1f(u_ghost_alpha, kGhostAlpha);
  glDepthFunc(GL_GREATER);
  draw(geometry.xray);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
}

// everything the receivers' and the sky's pixels depend on, as bytes: the frame's size
// and samples, the camera, the lights and sky colours, the receivers' vertices and indices
void GlRenderer::Impl::buildBackgroundKey(const Scene& scene, int width, int height,
                                          const Eigen::Matrix4d& view_proj, const Lighting& lighting) {
  key.clear();
  appendValue(key, width);
  appendValue(key, height);
  appendValue(key, samples);
  const Camera& c = scene.camera;
  for (const Eigen::Vector3d* v : {&c.p_WEye, &c.p_WTarget, &c.up_W}) appendBytes(key, v->data(), 3);
  for (double v : {c.fovy_deg, c.z_near, c.z_far}) appendValue(key, v);
  const Eigen::Matrix4f vp = view_proj.cast<float>();
  appendBytes(key, vp.data(), 16);
  for (const Eigen::Vector3f* v : {&lighting.towards_light, &lighting.sun, &lighting.sky_ambient, &lighting.ground_ambient}) {
    appendBytes(key, v->data(), 3);
  }
  appendValue(key, scene.sky_top);
  appendValue(key, scene.sky_horizon);
  const Eigen::Vector2f fog = fogRange(list);
  appendBytes(key, fog.data(), 2);
  // the walls' ranges (each has its own stencil tag), then the ground's, which follow them
  appendValue(key, geometry.wall_ranges.size());
  for (const IndexRange& range : geometry.wall_ranges) appendValue(key, range.count);
  appendValue(key, geometry.ground.count);
  const std::uint32_t first = geometry.walls.first;
  const std::uint32_t end = geometry.ground.first + geometry.ground.count;
  if (first < end) {
    const auto begin_it = geometry.indices.begin() + first;
    const auto end_it = geometry.indices.begin() + end;
    const auto [lo, hi] = std::minmax_element(begin_it, end_it);
    const std::uint32_t base = *lo;
    for (auto it = begin_it; it != end_it; ++it) appendValue(key, *it - base);
    appendBytes(key, geometry.vertices.data() + base, static_cast<std::size_t>(*hi - base) + 1);
  }
}

// colour, depth and stencil of one framebuffer into another of the same size and samples
void GlRenderer::Impl::copyFramebuffer(GLuint from, GLuint to, int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
}

void GlRenderer::Impl::renderFrame(const Scene& scene, int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
    throw std::invalid_argument("GlRenderer: frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1.." + std::to_string(max_size));
  }
  // everything that can fail on bad input (mesh files) happens before any GL state changes
  buildDrawList(scene, list);
  buildFrameGeometry(list, meshes, frameView(scene.camera, height), scene.light.towards_light_W, geometry);
  buildText(scene, width, height);

  stats = RenderStats{};
  stats.instances = static_cast<int>(list.opaque.size() + list.walls.size() + list.ground.size() +
                                     list.xray.size() + list.transparent.size());
  stats.vertices = static_cast<long>(geometry.vertices.size());
  if (samples > 1) ensureTarget(msaa, width, height, samples);
  ensureTarget(resolve, width, height, 0);
  upload();

  const double aspect = static_cast<double>(width) / height;
  const Eigen::Matrix4d view_proj = projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera);
  const Eigen::Vector3f eye = scene.camera.p_WEye.cast<float>();
  const Lighting lighting = lightingOf(scene);

  glBindFramebuffer(GL_FRAMEBUFFER, samples > 1 ? msaa.fbo : resolve.fbo);
  glViewport(0, 0, width, height);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilMask(0xFF);
  const GLuint target = samples > 1 ? msaa.fbo : resolve.fbo;
  // the background: receivers, then the sky where they left the stencil at 0. The solids
  // only ever replace its pixels (opaque, no blending), so drawing the sky before them
  // gives the same frame as drawing it after them where they left it uncovered.
  bool cached = false;
  if (def.cache_background) {
    buildBackgroundKey(scene, width, height, view_proj, lighting);
    cached = background_valid && key == background_key;
  }
  stats.background_cached = cached;
  if (cached) {
    copyFramebuffer(background.fbo, target, width, height);
  } else {
    // the sky's colour below the horizon, where the sky pass does not draw
    glClearColor(0.92f * scene.sky_horizon.r, 0.92f * scene.sky_horizon.g, 0.92f * scene.sky_horizon.b, 0.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    drawReceivers(scene, lighting, view_proj, eye);
    drawSky(scene, view_proj, eye);
    // the same view twice in a row: likely a fixed camera, so keep this background (a
    // moving camera never pays for the copy)
    if (def.cache_background && key == previous_key) {
      ensureTarget(background, width, height, samples);
      copyFramebuffer(target, background.fbo, width, height);
      background_key = key;
      background_valid = true;
    }
  }
  if (def.cache_background) previous_key.swap(key);
  glBindFramebuffer(GL_FRAMEBUFFER, target);

  drawSolids(lighting, view_proj, eye);
  if (def.shadows) drawShadows(lighting, view_proj);
  // translucent shapes and ghosts write no depth
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_FALSE);
  drawTranslucent(view_proj);
  glDisable(GL_DEPTH_TEST);
  drawText(width, height);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  stats.triangles = static_cast<long>(geometry.indices.size() / 3);

  if (samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve.fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  has_frame = true;
}

GlRenderer::GlRenderer(const GlRendererDef& def) : impl_(std::make_unique<Impl>(def)) {}

GlRenderer::~GlRenderer() = default;

void GlRenderer::render(const Scene& scene, int width, int height) {
  impl_->renderFrame(scene, width, height);
}

namespace {

void readPixels(unsigned fbo, int w, int h, std::vector<std::uint8_t>& rgba) {
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace

void GlRenderer::readRgb(ImageRgb8& image) {
  Impl& d = *impl_;
  if (!d.has_frame) throw std::logic_error("GlRenderer::readRgb before any render()");
  const int w = d.resolve.width;
  const int h = d.resolve.height;
  readPixels(d.resolve.fbo, w, h, d.readback);
  resolveFrame(d.readback.data(), w, h, d.def.antialiasing == AntiAliasing::EdgeFilter, d.text_rects,
               image, d.luma, d.def.resolve_threads);
}

void GlRenderer::readRaw(RawFrame& raw) {
  Impl& d = *impl_;
  if (!d.has_frame) throw std::logic_error("GlRenderer::readRaw before any render()");
  raw.width = d.resolve.width;
  raw.height = d.resolve.height;
  raw.antialias = d.def.antialiasing == AntiAliasing::EdgeFilter;
  raw.keep_sharp = d.text_rects;
  readPixels(d.resolve.fbo, raw.width, raw.height, raw.rgba);
}

ImageRgb8 GlRenderer::renderImage(const Scene& scene, int width, int height) {
  render(scene, width, height);
  ImageRgb8 image;
  readRgb(image);
  return image;
}

void GlRenderer::renderToFramebuffer(const Scene& scene, unsigned framebuffer, int width, int height) {
  impl_->renderFrame(scene, width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->resolve.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
}

void GlRenderer::preloadMesh(const std::string& path) { impl_->meshes.idForPath(path); }

const RenderStats& GlRenderer::stats() const { return impl_->stats; }

int GlRenderer::msaaSamples() const { return impl_->samples; }

const std::vector<std::uint8_t>& GlRenderer::lastReadback() const { return impl_->readback; }

}  // namespace pushsim::engine
