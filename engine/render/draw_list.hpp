#pragma once
// Scene -> instances of unit meshes: the first, GL-free step of the renderer. Every shape,
// marker, arrow and polyline becomes a unit primitive (or a mesh file) with a 3x4 model
// matrix; frame_geometry.hpp then bakes them into world-space vertex streams.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/render/scene.hpp"

namespace pushsim::engine {

/// The unit meshes of mesh_data.hpp, in the renderer's mesh-table order.
enum class PrimitiveMesh { Box, Sphere, Cylinder, Cone, Quad };
inline constexpr int kPrimitiveMeshCount = 5;

struct DrawInstance {
  PrimitiveMesh primitive = PrimitiveMesh::Box;
  const std::string* mesh_path = nullptr;  ///< non-null: a mesh file instead of `primitive`
  /// unit mesh -> world: p_W = M_WL * [p_L; 1]; its linear part is rotation * diagonal scale
  Eigen::Matrix<float, 3, 4> M_WL = Eigen::Matrix<float, 3, 4>::Zero();
  Rgba color;
  float grid_cell = 0.0f;  ///< [m], 0 = no grid (drawn on walls and the ground only)
  float emissive = 0.0f;   ///< share of the unlit colour in [0, 1]; markers stand out
  float specular = 0.25f;  ///< Blinn-Phong highlight strength
  bool casts_shadow = true;
  /// > 0: left out when its radius covers fewer pixels than this on screen (the round
  /// joints of thin polylines, invisible between their segments when small)
  float min_radius_px = 0.0f;
};

/// A text label anchored at a world point, drawn in screen space by the renderer.
struct DrawLabel {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
  std::string text;
  Rgba color;
};

/// The instances of one frame, by pass. Reused between frames: buildDrawList only clears
/// the vectors, so their capacity (and the strings) are kept.
struct DrawList {
  std::vector<DrawInstance> opaque;       ///< bodies and candidates
  std::vector<DrawInstance> walls;        ///< receive shadows, cast them onto the ground
  std::vector<DrawInstance> ground;       ///< receives shadows only
  std::vector<DrawInstance> xray;         ///< markers and arrows: also shown ghosted when hidden
  std::vector<DrawInstance> transparent;  ///< alpha < 1, blended after the opaque passes
  std::vector<DrawLabel> labels;
  std::vector<Eigen::Vector3d> scratch_points;  ///< working memory of buildDrawList
};

/// Fills `out` from `scene`. Instances point into `scene` (mesh paths), so `scene` must
/// outlive the use of `out`. Zero forces and degenerate polyline segments are skipped.
void buildDrawList(const Scene& scene, DrawList& out);

/// Model matrix of a unit primitive: rotation R_WL, per-axis scale, centre p_WL [m].
Eigen::Matrix<float, 3, 4> unitMeshMatrix(const Eigen::Matrix3d& R_WL,
                                          const Eigen::Vector3d& scale,
                                          const Eigen::Vector3d& p_WL);

}  // namespace pushsim::engine
