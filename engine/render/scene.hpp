#pragma once
// The plain-data Scene the renderer draws: no Bullet, no GL, only Eigen and the standard
// library. app/ fills it every frame from the physics world and the controller telemetry
// (as MuJoCo's mjv_updateScene does before mjr_render), so the renderer never sees Bullet.
//
// Frames and units: everything is in the world frame W (z up, x forward, y left), lengths
// in [m], forces in [N]. Colours are sRGB display values in [0, 1], alpha 1 = opaque.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "engine/render/camera.hpp"

namespace pushsim::engine {

/// An sRGB colour with alpha, each channel in [0, 1].
struct Rgba {
  float r = 1.0f;
  float g = 1.0f;
  float b = 1.0f;
  float a = 1.0f;
};

enum class GeometryKind { Box, Sphere, Cylinder, Capsule, Plane, Mesh };

/// One drawable shape, with the size conventions of URDF <visual><geometry>.
/// The geometry frame G is centred on the shape; cylinders and capsules run along G's z.
struct SceneGeometry {
  GeometryKind kind = GeometryKind::Box;
  Eigen::Vector3d box_size{1.0, 1.0, 1.0};  ///< Box: full edge lengths along G's x, y, z [m]
                                             ///< Plane: x, y are its full extents [m]
  double radius = 0.05;  ///< Sphere, Cylinder, Capsule radius [m]
  double length = 0.1;   ///< Cylinder: full length; Capsule: distance between cap centres [m]
  std::string mesh_path;                       ///< Mesh: an OBJ or STL file, loaded via assimp
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};   ///< Mesh: scale of the file's units to [m]
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  ///< pose of G in the world
  Rgba color{0.7f, 0.7f, 0.7f, 1.0f};
  double grid_cell = 0.0;  ///< > 0 draws grid lines every grid_cell [m] on flat faces
  bool casts_shadow = true;
};

SceneGeometry makeBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WG, Rgba color);
SceneGeometry makeSphere(double radius, const Eigen::Vector3d& p_WG, Rgba color);
SceneGeometry makeCylinder(double radius, double length, const Eigen::Isometry3d& X_WG,
                           Rgba color);
SceneGeometry makeCapsule(double radius, double length, const Eigen::Isometry3d& X_WG,
                          Rgba color);
SceneGeometry makeMesh(const std::string& path, const Eigen::Vector3d& scale,
                       const Eigen::Isometry3d& X_WG, Rgba color);

/// The ground as a box whose top face is the plane z = top_z, with a grid.
/// @param extent  full side length of the square ground [m]
SceneGeometry makeGround(double top_z = 0.0, double extent = 40.0, double grid_cell = 0.5);

/// The state of a candidate hand-contact point (thesis ch. 5), shown by its sphere's colour.
enum class CandidateState { Available, Reachable, Chosen, InContact };

struct SceneCandidate {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();     ///< point on the surface [m]
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();    ///< outward surface normal (unit)
  CandidateState state = CandidateState::Available;
};

/// A force drawn as an arrow of length |f_W| * scale, where scale comes from SceneStyle.
struct SceneArrow {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< application point [m]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force [N]
  std::string label;  ///< drawn next to the arrow's tail, e.g. formatForce(150) = "150 N"
};

/// A planned footstep: the sole rectangle, centred at the sole frame F's origin.
struct SceneFootstep {
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< sole frame, z up [m]
  double length = 0.22;  ///< along F's x [m]
  double width = 0.10;   ///< along F's y [m]
  bool is_left = true;   ///< picks the left or right footstep colour
  bool current = false;  ///< the step in progress: drawn highlighted
};

/// Colours and sizes of the overlays. Defaults give a readable 720p frame.
struct SceneStyle {
  Rgba available{0.62f, 0.62f, 0.64f, 1.0f};  ///< grey
  Rgba reachable{0.15f, 0.80f, 0.25f, 1.0f};  ///< green
  Rgba chosen{1.00f, 0.55f, 0.05f, 1.0f};     ///< orange
  Rgba in_contact{0.95f, 0.10f, 0.55f, 1.0f}; ///< magenta
  double candidate_radius = 0.025;  ///< [m]

  double push_arrow_scale = 0.004;     ///< push arrow length per force [m/N]; 150 N -> 0.6 m
  double contact_arrow_scale = 0.0008; ///< contact force arrow length per force [m/N]
  double arrow_radius = 0.012;         ///< shaft radius of push arrows [m]
  Rgba push_arrow{0.90f, 0.12f, 0.10f, 1.0f};
  Rgba contact_arrow{0.10f, 0.45f, 0.95f, 1.0f};

  double marker_radius = 0.025;  ///< CoM sphere, ZMP/CoP discs [m]
  Rgba com{1.00f, 0.85f, 0.10f, 1.0f};
  Rgba zmp{0.90f, 0.10f, 0.10f, 1.0f};
  Rgba cop{0.10f, 0.70f, 0.95f, 1.0f};
  Rgba support_polygon{0.10f, 0.35f, 0.95f, 1.0f};
  double line_width = 0.008;  ///< polyline thickness [m]
  Rgba com_preview{1.00f, 0.85f, 0.10f, 1.0f};
  Rgba zmp_preview{0.90f, 0.20f, 0.20f, 1.0f};
  Rgba left_footstep{0.20f, 0.45f, 1.00f, 0.45f};
  Rgba right_footstep{1.00f, 0.35f, 0.20f, 0.45f};
  Rgba current_footstep{1.00f, 1.00f, 1.00f, 1.0f};  ///< outline of the step in progress
  Rgba zmp_trail{0.55f, 0.05f, 0.05f, 1.0f};
  Rgba slack{0.95f, 0.10f, 0.95f, 1.0f};  ///< the MPC's ZMP slack (eq. 5.10), magenta

  Rgba text{1.0f, 1.0f, 1.0f, 1.0f};
  Rgba text_panel{0.0f, 0.0f, 0.0f, 0.45f};  ///< background behind the overlay lines
  int text_scale = 0;  ///< pixel size of the bitmap font; 0 picks it from the frame height
};

/// The directional sun light. Shadows are cast along -towards_light_W.
struct SceneLight {
  Eigen::Vector3d towards_light_W = Eigen::Vector3d(-0.45, -0.35, 1.0).normalized();
  Rgba color{1.0f, 0.97f, 0.92f, 1.0f};
  float intensity = 1.0f;   ///< scales color for the direct light
  float ambient = 0.32f;    ///< sky/ground hemisphere light relative to the sun
};

/// Everything one frame shows.
struct Scene {
  Camera camera;
  SceneLight light;
  SceneStyle style;
  Rgba sky_top{0.36f, 0.53f, 0.75f, 1.0f};
  Rgba sky_horizon{0.80f, 0.86f, 0.92f, 1.0f};

  std::optional<SceneGeometry> ground = makeGround();
  double ground_z = 0.0;                ///< height of the ground's top face [m]; markers lie on it
  std::vector<SceneGeometry> walls;     ///< usually one box
  std::vector<SceneGeometry> bodies;    ///< the robot's link visuals and any other props

  std::vector<SceneCandidate> candidates;      ///< hand-contact candidates
  std::vector<SceneArrow> push_arrows;         ///< drawn with the tip at p_W (pushing into it)
  std::vector<SceneArrow> contact_arrows;      ///< contact forces, drawn from p_W along f_W

  std::optional<Eigen::Vector3d> p_WCom;  ///< CoM [m]; also drawn projected onto the ground
  std::optional<Eigen::Vector3d> p_WZmp;  ///< measured ZMP [m]
  std::vector<Eigen::Vector3d> p_WCop;    ///< per-foot centres of pressure [m]
  std::vector<Eigen::Vector3d> support_polygon_W;  ///< closed polygon vertices, in order [m]
  std::vector<SceneFootstep> footsteps;            ///< planned footsteps
  std::vector<Eigen::Vector3d> com_preview_W;      ///< CoM preview polyline [m]
  std::vector<Eigen::Vector3d> zmp_preview_W;      ///< ZMP preview polyline [m]
  std::vector<Eigen::Vector3d> zmp_trail_W;        ///< the measured ZMP of the last moments [m]
  /// the MPC's slack: per sample that needs it, from the planned ZMP to where its bounds
  /// would have to be (ZMP + S), on the ground [m]
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> slack_W;
  std::optional<Eigen::Vector3d> p_WComRef;        ///< a walking controller's CoM reference [m]

  std::vector<std::string> overlay_lines;  ///< text drawn at the top left, one per line
};

/// "150 N" for 150.2; "12.5 N" below 100 N. Used for push arrow labels.
std::string formatForce(double newtons);

}  // namespace pushsim::engine
