#include "app/runner/scene_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/walking/walking_plan_view.hpp"

namespace pushsim::app {
namespace {

engine::Rgba toRgba(const Eigen::Vector4d& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]),
          static_cast<float>(c[3])};
}

engine::SceneGeometry visualGeometry(const control::Geometry& g, const Eigen::Isometry3d& X_WG) {
  const engine::Rgba color = toRgba(g.rgba);
  switch (g.shape.type) {
    case control::Shape::Type::Box:
      return engine::makeBox(g.shape.size, X_WG, color);
    case control::Shape::Type::Sphere:
      return engine::makeSphere(g.shape.size.x(), X_WG.translation(), color);
    case control::Shape::Type::Cylinder:
      return engine::makeCylinder(g.shape.size.x(), g.shape.size.y(), X_WG, color);
    case control::Shape::Type::Mesh:
      return engine::makeMesh(g.shape.mesh_path, g.shape.mesh_scale, X_WG, color);
  }
  return engine::makeBox(g.shape.size, X_WG, color);
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::string overlayLine(const char* format, double value) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

}  // namespace

std::vector<Eigen::Vector3d> supportPolygon(const engine::ContactReport& contacts) {
  std::vector<Eigen::Vector2d> pts;
  for (const engine::ContactPoint& c : contacts.points) {
    if (c.surface != engine::ContactSurface::Ground || c.normal_force <= 0.0) continue;
    if (c.body != contacts.left_foot.body && c.body != contacts.right_foot.body) continue;
    pts.push_back(c.p_W.head<2>());
  }
  std::vector<Eigen::Vector3d> out;
  if (pts.size() < 3) {
    for (const Eigen::Vector2d& p : pts) out.emplace_back(p.x(), p.y(), 0.0);
    return out;
  }
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  const std::size_t n = k - 1;  // the last point repeats the first
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(hull[i].x(), hull[i].y(), 0.0);
  return out;
}

void buildScene(const SimLoop& loop, const engine::CameraPresetDef& camera,
                const SceneOverlays& overlays, engine::Scene& scene) {
  const control::Model& model = loop.model();
  const engine::PhysicsWorld& world = loop.world();
  const engine::WorldDef& wdef = loop.scenario().world;
  const TickRecord& r = loop.record();
  const engine::ContactReport& contacts = world.contacts();

  scene.camera = engine::presetCamera(camera, r.p_WCom);

  scene.bodies.clear();
  if (overlays.robot) {
    for (const control::Geometry& g : model.visuals) {
      scene.bodies.push_back(visualGeometry(g, world.bodyPose(g.body) * g.X_BG));
    }
  }

  scene.walls.clear();
  if (overlays.wall && wdef.wall.enabled) {
    Eigen::Isometry3d X_WWall = Eigen::Isometry3d::Identity();
    X_WWall.translation() = wdef.wall.p_WCenter;
    X_WWall.linear() = Eigen::AngleAxisd(wdef.wall.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    engine::SceneGeometry wall = engine::makeBox(wdef.wall.size, X_WWall, {0.86f, 0.80f, 0.70f, 1.0f});
    wall.grid_cell = 0.25;
    scene.walls.push_back(wall);
  }

  scene.candidates.clear();
  if (overlays.candidates) {
    const ContactReachState* reach = loop.contactReach();
    // the point the hand goes for or holds (walking_lqr's hand_contact telemetry)
    int chosen = -1;
    const control::Telemetry& tm = loop.controller().telemetry();
    const auto it = std::find(tm.names.begin(), tm.names.end(), "hand_contact");
    if (it != tm.names.end()) chosen = static_cast<int>(tm.values[it - tm.names.begin()]);
    for (std::size_t i = 0; i < wdef.contact_points.size(); ++i) {
      const engine::ContactPointDef& c = wdef.contact_points[i];
      engine::SceneCandidate s;
      s.p_W = c.p_W;
      s.n_W = c.normal_W;
      // grey out of reach, green within a hand's reach now (engine/hand/hand_reachability)
      s.state = reach != nullptr && reach->arm[i] != ReachingArm::None ? engine::CandidateState::Reachable
                                                                        : engine::CandidateState::Available;
      if (static_cast<int>(i) == chosen) s.state = engine::CandidateState::Chosen;
      // a candidate the robot is pressing on right now
      for (const engine::ContactPoint& p : contacts.points) {
        if (p.surface == engine::ContactSurface::Wall && (p.p_W - c.p_W).norm() < 0.05) {
          s.state = engine::CandidateState::InContact;
        }
      }
      scene.candidates.push_back(s);
    }
  }

  scene.push_arrows.clear();
  if (overlays.push_arrows) {
    for (const TickRecord::ActivePush& p : r.active_pushes) {
      scene.push_arrows.push_back({p.p_W, p.f_W, engine::formatForce(p.f_W.norm())});
    }
  }

  scene.contact_arrows.clear();
  if (overlays.contact_arrows) {
    for (const engine::FootContact* foot : {&contacts.left_foot, &contacts.right_foot}) {
      if (!foot->in_contact) continue;
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (const engine::ContactPoint& c : contacts.points) {
        if (c.body == foot->body && c.surface == engine::ContactSurface::Ground) f += c.f_W;
      }
      scene.contact_arrows.push_back({foot->cop_W, f, ""});
    }
    for (const engine::ContactPoint& c : contacts.points) {
      if (c.surface == engine::ContactSurface::Wall) scene.contact_arrows.push_back({c.p_W, c.f_W, ""});
    }
  }

  scene.p_WCom.reset();
  if (overlays.com) scene.p_WCom = r.p_WCom;
  scene.p_WZmp.reset();
  scene.p_WCop.clear();
  if (overlays.zmp) {
    if (contacts.zmp_W.allFinite()) scene.p_WZmp = contacts.zmp_W;
    for (const engine::FootContact* foot : {&contacts.left_foot, &contacts.right_foot}) {
      if (foot->in_contact) scene.p_WCop.push_back(foot->cop_W);
    }
  }
  scene.support_polygon_W.clear();
  if (overlays.support_polygon) scene.support_polygon_W = supportPolygon(contacts);

  // a walking controller's plan: the footsteps, the ZMP reference ahead, the CoM reference
  scene.footsteps.clear();
  scene.zmp_preview_W.clear();
  scene.com_preview_W.clear();
  scene.slack_W.clear();
  scene.p_WComRef.reset();
  const control::WalkingPlanView* plan = loop.controller().walkingPlan();
  if (plan != nullptr && overlays.plan) {
    const Eigen::Vector2d centre = plan->sole.center();
    for (const control::PlannedFootstep& f : plan->footsteps) {
      if (f.status == control::FootstepStatus::Start || f.status == control::FootstepStatus::Done) continue;
      engine::SceneFootstep step;
      Eigen::Isometry3d X = f.pose.isometry();
      X.translation().head<2>() = f.pose.toWorld(centre);
      step.X_WF = X;
      step.length = plan->sole.x_max - plan->sole.x_min;
      step.width = plan->sole.y_max - plan->sole.y_min;
      step.is_left = f.side == control::Side::Left;
      step.current = f.status == control::FootstepStatus::Current;
      scene.footsteps.push_back(step);
    }
    for (const Eigen::Vector2d& p : plan->zmp_ref_W) scene.zmp_preview_W.emplace_back(p.x(), p.y(), 0.0);
    scene.p_WComRef = plan->p_WCom_ref;
    // the MPC's horizon: its CoM at the reference's height, the slack where it is needed
    // (1 mm and more; below that it is the penalty's rounding, docs/mpc.md)
    if (plan->mpc) {
      for (const Eigen::Vector2d& p : plan->mpc_com_W) scene.com_preview_W.emplace_back(p.x(), p.y(), plan->p_WCom_ref.z());
      for (size_t i = 0; i < plan->mpc_slack_W.size() && i < plan->mpc_zmp_W.size(); ++i) {
        const Eigen::Vector2d& z = plan->mpc_zmp_W[i];
        const Eigen::Vector2d b = z + plan->mpc_slack_W[i];
        if (plan->mpc_slack_W[i].norm() >= 1e-3) scene.slack_W.emplace_back(Eigen::Vector3d(z.x(), z.y(), 0.0), Eigen::Vector3d(b.x(), b.y(), 0.0));
      }
    }
  }
  scene.zmp_trail_W.clear();
  if (overlays.zmp) {
    for (const Eigen::Vector2d& p : loop.zmpTrail()) scene.zmp_trail_W.emplace_back(p.x(), p.y(), 0.0);
  }

  scene.overlay_lines.clear();
  if (overlays.text) {
    scene.overlay_lines.push_back(overlayLine("t = %.2f s", r.t));
    scene.overlay_lines.push_back(overlayLine("push %.0f N", r.push_force_W.norm()) +
                                  overlayLine("   impulse %.1f N s", r.push_impulse_W.norm()));
    std::string state = loop.scenario().controller.type;
    const std::string& cs = loop.controller().telemetry().state;
    if (!cs.empty()) state += ": " + cs;
    if (loop.fall().fell) state += "  FELL (" + loop.fall().reason + ")";
    scene.overlay_lines.push_back(state);
  }
}

}  // namespace pushsim::app
