#pragma once
// SimLoop -> render Scene: the robot's visuals at their current poses, the wall and its
// candidate contact points, push and contact force arrows, CoM, ZMP, CoPs, the support
// polygon and a text overlay. The renderer never sees Bullet (DESIGN.md).
#include <string>

#include "app/runner/sim_loop.hpp"
#include "engine/render/scene.hpp"

namespace pushsim::app {

struct SceneOverlays {
  bool robot = true;
  bool wall = true;
  bool candidates = true;
  bool push_arrows = true;
  bool contact_arrows = true;
  bool com = true;         // CoM and its ground projection
  bool zmp = true;         // measured ZMP and per-foot CoPs
  bool support_polygon = true;
  bool plan = true;        // a walking controller's footsteps, ZMP and CoM references
  bool text = true;
};

/// Fills `scene` for the loop's current tick; the camera follows `camera`. Reuses the
/// vectors of `scene`, so calling it every frame does not reallocate once sizes settle.
void buildScene(const SimLoop& loop, const engine::CameraPresetDef& camera,
                const SceneOverlays& overlays, engine::Scene& scene);

/// The convex hull (counter-clockwise, z = 0) of the ground contact points of the feet [m].
std::vector<Eigen::Vector3d> supportPolygon(const engine::ContactReport& contacts);

}  // namespace pushsim::app
