#pragma once
// Pushes made like in a game: press on a body, drag away from it to aim (a slingshot: the
// arrow runs from the cursor to the body), release to push. The arrow's length is the
// force at the scale the renderer draws push arrows with, so what is aimed is what acts.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/render/camera.hpp"
#include "engine/world/push.hpp"

namespace pushsim::app {

struct PushSettings {
  double force = 150.0;          // magnitude of preset pushes, and the last push's [N]
  double duration = 0.1;         // [s]
  bool force_from_drag = true;   // false: drags set only the direction, the force is `force`
  double max_force = 1500.0;     // drags saturate here [N]
  double arrow_scale = 0.004;    // drawn arrow length per force [m/N] (SceneStyle)
  double dead_zone = 6.0;        // drags shorter than this cancel [px]
  std::string preset_link = "chest";  // where preset pushes act: the scenario's trunk (robot.yaml `trunk`)
  Eigen::Vector3d preset_point = Eigen::Vector3d::Zero();  // in that link's frame [m]
};

/// The preset directions of the keyboard shortcuts, in the world frame (x forward, y left):
/// Front pushes the robot forward (+x), Back backwards, Left towards +y, Right towards -y.
enum class PresetDirection { Front, Back, Left, Right };
Eigen::Vector3d presetDirection(PresetDirection d);

/// The force of a drag of `drag_px` pixels (x right, y down) that started on a body point
/// p_WAnchor, seen by `camera` in a view `height` pixels high.
/// - horizontal (default): screen right/left aims along the camera's horizontal right, and
///   screen down/up along its horizontal viewing direction; the force stays horizontal.
/// - vertical: aims in the view plane (screen up is world up as the camera sees it).
/// The push acts against the drag, and its magnitude is the drag length at the anchor's
/// depth divided by arrow_scale (or settings.force), capped at max_force.
/// Empty inside the dead zone.
std::optional<Eigen::Vector3d> dragForce(const engine::Camera& camera, int height,
                                         const Eigen::Vector3d& p_WAnchor,
                                         const Eigen::Vector2d& drag_px, bool vertical,
                                         const PushSettings& settings);

/// A constant push of force f_W (non-zero) at p_L of `link`, from `start` for `duration`.
/// Its direction is stableUnit(f_W).
engine::PushDef makePush(const std::string& name, const std::string& link,
                         const Eigen::Vector3d& p_L, const Eigen::Vector3d& f_W, double start,
                         double duration);

/// The unit vector along `direction` (finite, non-zero) that normalisation leaves unchanged,
/// u.normalized() == u to the bit, within a few ulps of direction.normalized(). The scenario
/// loader normalises directions, so a push saved with such a direction reads back the same.
/// @throws std::invalid_argument for a zero or non-finite direction.
Eigen::Vector3d stableUnit(const Eigen::Vector3d& direction);

}  // namespace pushsim::app
