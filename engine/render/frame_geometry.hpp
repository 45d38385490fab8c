#pragma once
// DrawList -> world-space vertex and index streams for one frame, in a few contiguous ranges.
//
// Why on the CPU: llvmpipe (Mesa's software rasterizer, what headless machines without a GPU
// run) handles each instance of an instanced draw almost like a separate draw call, about
// 20-40 us each. Transforming the few tens of thousands of vertices here instead lets the
// renderer draw a whole frame with about ten draw calls. Round primitives get as many facets
// as their size on screen needs, and each shadow receiver gets only the casters whose
// shadow can reach it, in a coarse version. GL-free, so it is unit-tested.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/render/camera.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/mesh_library.hpp"

namespace pushsim::engine {

/// One vertex as the shaders read it (44 bytes).
struct WorldVertex {
  float position[3];        ///< [m], world frame
  float normal[3];          ///< unit, world frame
  std::uint8_t color[4];    ///< sRGB and alpha
  std::uint8_t params[4];   ///< emissive, specular, casts shadow (0 or 255), unused
  float grid[3];            ///< in-face coordinates u, v [m] and grid cell [m]; (0.5, 0.5, 1)
                            ///< when the shape has no grid
};
static_assert(sizeof(WorldVertex) == 44, "the vertex layout is shared with the shaders");

/// A run of the index stream, drawn with one call.
struct IndexRange {
  std::uint32_t first = 0;  ///< first index
  std::uint32_t count = 0;  ///< number of indices
};

/// Stencil values that tag receiver pixels: even values name the receiver, and a shadow
/// adds one, so no pixel is darkened twice. 0 is the sky (nothing drawn).
inline constexpr int kGroundStencil = 2;
inline constexpr int kMaxShadowedWalls = 125;
inline constexpr int wallStencil(int wall) { return 4 + 2 * wall; }

/// A face that receives planar shadows: the plane n_W . p = d, n_W pointing to the lit side,
/// bounded by the rectangle centre_W +- half_u u_W +- half_v v_W.
struct ShadowReceiver {
  Eigen::Vector3f n_W = Eigen::Vector3f::UnitZ();
  float d = 0.0f;    ///< [m]
  Eigen::Vector3f centre_W = Eigen::Vector3f::Zero();
  Eigen::Vector3f u_W = Eigen::Vector3f::UnitX();
  Eigen::Vector3f v_W = Eigen::Vector3f::UnitY();
  float half_u = 0.0f;  ///< [m]
  float half_v = 0.0f;  ///< [m]
  int stencil = kGroundStencil;  ///< stencil value of its pixels: kGroundStencil or wallStencil(i)
  bool ground = true;
  IndexRange closed;  ///< casters that are closed solids (their far sides can be culled)
  IndexRange open;    ///< casters drawn double-sided
};

/// Where the frame is seen from, for choosing levels of detail.
struct FrameView {
  Eigen::Vector3d p_WEye = Eigen::Vector3d::Zero();  ///< [m]
  double focal_px = 1000.0;  ///< pixels per unit of tangent: 0.5 * height / tan(fovy / 2)
};

FrameView frameView(const Camera& camera, int height_px);

/// The frame's streams. The colour-pass ranges follow each other in this order; the
/// receivers' caster ranges come after them. Triangles of closed solids facing away from
/// the eye (colour pass) or from the light (casters) are left out.
struct FrameGeometry {
  std::vector<WorldVertex> vertices;
  std::vector<std::uint32_t> indices;
  IndexRange closed;       ///< opaque closed solids: back faces culled
  IndexRange open;         ///< opaque mesh files: drawn double-sided
  IndexRange xray;         ///< markers and arrows (closed primitives)
  IndexRange walls;        ///< shadow receivers with a grid
  std::vector<IndexRange> wall_ranges;  ///< each wall's part of `walls`, in list order
  IndexRange ground;       ///< shadow receiver with a grid
  IndexRange transparent;  ///< alpha < 1, back to front
  std::vector<ShadowReceiver> receivers;

  // working memory
  std::vector<int> scratch_ids;
  std::vector<std::pair<float, int>> scratch_order;
  std::vector<std::vector<std::uint32_t>> scratch_casters;
  std::vector<std::uint32_t> scratch_triangles;
};

/// Bakes `list` into `out` (reusing its allocations).
/// @param towards_light_W   unit direction to the sun, for the receivers and their casters
/// @throws std::runtime_error naming a mesh file that cannot be loaded; the streams of
///         `out` are then left unchanged.
void buildFrameGeometry(const DrawList& list, MeshLibrary& meshes, const FrameView& view,
                        const Eigen::Vector3d& towards_light_W, FrameGeometry& out);

}  // namespace pushsim::engine
