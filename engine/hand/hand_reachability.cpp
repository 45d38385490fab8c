#include "engine/hand/hand_reachability.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"

namespace pushsim::engine {

void validateHandReachDef(const HandReachDef& def) {
  try {
    control::validateArmReachDef(def.ik);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("HandReachDef.ik: ") + e.what());
  }
  if (!(std::isfinite(def.standoff) && def.standoff >= 0.0)) {
    throw std::invalid_argument("HandReachDef.standoff must be finite and >= 0 [m]");
  }
  if (def.path_samples < 1) throw std::invalid_argument("HandReachDef.path_samples must be >= 1");
}

const char* toString(ReachVerdict verdict) {
  switch (verdict) {
    case ReachVerdict::Reachable: return "reachable";
    case ReachVerdict::OutOfReach: return "out_of_reach";
    case ReachVerdict::SelfCollision: return "self_collision";
    case ReachVerdict::WallCollision: return "wall_collision";
  }
  return "?";
}

namespace {

// one collision shape of the robot, on its body
struct BodyShape {
  int body = 0;
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  std::unique_ptr<fcl::CollisionObjectd> object;
};

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const control::Model& model, const control::Geometry& g) {
  switch (g.shape.type) {
    case control::Shape::Type::Box:
      return std::make_shared<fcl::Boxd>(g.shape.size.x(), g.shape.size.y(), g.shape.size.z());
    case control::Shape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(g.shape.size.x());
    case control::Shape::Type::Cylinder:  // both along z, centred
      return std::make_shared<fcl::Cylinderd>(g.shape.size.x(), g.shape.size.y());
    case control::Shape::Type::Mesh:
      break;
  }
  throw std::invalid_argument(model.source + ": link '" + g.link +
                              "': mesh collision geometry is not supported by the reachability check; use "
                              "boxes, spheres and cylinders");
}

bool touching(fcl::CollisionObjectd& a, fcl::CollisionObjectd& b) {
  // the boxes around them first (computeAABB after every pose): most pairs are far apart
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

}  // namespace

struct HandReachability::Impl {
  const control::Model* model = nullptr;
  control::ArmChain arm;
  HandReachDef def;
  control::Data data;
  std::vector<BodyShape> shapes;
  std::vector<int> arm_shapes;    // indices into shapes
  std::vector<int> other_shapes;  // the rest of the robot
  std::set<std::pair<int, int>> allowed;  // (arm shape, other shape) touching at rest
  std::unique_ptr<fcl::CollisionObjectd> wall;

  explicit Impl(const control::Model& m) : model(&m), data(m) {}

  void place(BodyShape& s) {
    const Eigen::Isometry3d X_WG = data.X_WB[static_cast<std::size_t>(s.body)] * s.X_BG;
    s.object->setTransform(X_WG.linear(), X_WG.translation());
    s.object->computeAABB();
  }

  Eigen::VectorXd posed_q;  // the configuration the tree and the shapes off the arm are posed at

  void pose(const Eigen::VectorXd& q) {
    control::forwardKinematics(*model, data, q);
    for (BodyShape& s : shapes) place(s);
    posed_q = q;
  }

  // the robot at q for a check: a period checks every candidate from the same q, so the tree's
  // pass and the shapes off the arm are redone only when q changed (compared exactly); the
  // arm's bodies always, from the trunk's pose (the same bits as the tree's pass)
  void poseForCheck(const Eigen::VectorXd& q) {
    if (posed_q.size() != q.size() || posed_q != q) {
      control::forwardKinematics(*model, data, q);
      for (int o : other_shapes) place(shapes[static_cast<std::size_t>(o)]);
      posed_q = q;
    } else {
      control::forwardKinematicsBodies(*model, data, q, arm.bodies);
    }
  }

  // along a path only the arm moves: the rest of the robot keeps its pose from pose(), and the
  // arm's bodies are where the last solve left them (solveArmReachPosed: at its result)
  void placeArmShapes() {
    for (int a : arm_shapes) place(shapes[static_cast<std::size_t>(a)]);
  }

  ReachVerdict collidesPosed() {
    if (wall) {
      for (int a : arm_shapes) {
        if (touching(*shapes[static_cast<std::size_t>(a)].object, *wall)) return ReachVerdict::WallCollision;
      }
    }
    for (int a : arm_shapes) {
      for (int o : other_shapes) {
        if (allowed.count({a, o}) != 0) continue;
        if (touching(*shapes[static_cast<std::size_t>(a)].object, *shapes[static_cast<std::size_t>(o)].object)) {
          return ReachVerdict::SelfCollision;
        }
      }
    }
    return ReachVerdict::Reachable;
  }
};

HandReachability::HandReachability(const control::Model& model, const WallDef& wall, control::ArmChain arm,
                                   const HandReachDef& def, const Eigen::VectorXd& q_rest)
    : impl_(std::make_unique<Impl>(model)) {
  validateHandReachDef(def);
  if (arm.hand_frame < 0 || arm.joints.empty()) throw std::invalid_argument("HandReachability: empty arm");
  if (q_rest.size() != model.nq) throw std::invalid_argument("HandReachability: q_rest has the wrong size");
  Impl& im = *impl_;
  im.arm = std::move(arm);
  im.def = def;
  const std::set<int> arm_bodies(im.arm.bodies.begin(), im.arm.bodies.end());
  for (const control::Geometry& g : model.collisions) {
    BodyShape s;
    s.body = g.body;
    s.X_BG = g.X_BG;
    s.object = std::make_unique<fcl::CollisionObjectd>(fclShape(model, g));
    (arm_bodies.count(g.body) != 0 ? im.arm_shapes : im.other_shapes).push_back(static_cast<int>(im.shapes.size()));
    im.shapes.push_back(std::move(s));
  }
  if (im.arm_shapes.empty()) throw std::invalid_argument("HandReachability: the arm has no collision shapes");
  if (wall.enabled) {
    auto box = std::make_shared<fcl::Boxd>(wall.size.x(), wall.size.y(), wall.size.z());
    const Eigen::Matrix3d R = Eigen::AngleAxisd(wall.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    im.wall = std::make_unique<fcl::CollisionObjectd>(box, R, wall.p_WCenter);
    im.wall->computeAABB();
  }
  // an arm body and its nearest ancestor with a shape meet at their joint by construction (the
  // upper arm's cylinder ends inside the chest's box through the shapeless shoulder links): an
  // allowed pair in every posture, as adjacent links are in a planner's collision matrix
  std::set<int> shaped;
  for (const BodyShape& s : im.shapes) shaped.insert(s.body);
  for (int a : im.arm_shapes) {
    int p = model.bodies[static_cast<std::size_t>(im.shapes[static_cast<std::size_t>(a)].body)].parent;
    while (p >= 0 && shaped.count(p) == 0) p = model.bodies[static_cast<std::size_t>(p)].parent;
    for (int o : im.other_shapes) {
      if (im.shapes[static_cast<std::size_t>(o)].body == p) im.allowed.insert({a, o});
    }
  }
  im.pose(q_rest);
  for (int a : im.arm_shapes) {
    for (int o : im.other_shapes) {
      if (touching(*im.shapes[static_cast<std::size_t>(a)].object, *im.shapes[static_cast<std::size_t>(o)].object)) {
        im.allowed.insert({a, o});
      }
    }
  }
}

HandReachability::~HandReachability() = default;
HandReachability::HandReachability(HandReachability&&) noexcept = default;
HandReachability& HandReachability::operator=(HandReachability&&) noexcept = default;

const control::ArmChain& HandReachability::arm() const { return impl_->arm; }
int HandReachability::allowedPairs() const { return static_cast<int>(impl_->allowed.size()); }

ReachVerdict HandReachability::collides(const Eigen::VectorXd& q) {
  impl_->pose(q);
  return impl_->collidesPosed();
}

CandidateReach HandReachability::check(const Eigen::VectorXd& q, const ContactPointDef& contact) {
  Impl& im = *impl_;
  const control::Model& model = *im.model;
  CandidateReach out;
  const Eigen::Vector3d goal = contact.p_W + im.def.standoff * contact.normal_W.normalized();
  // the robot at q: every IK below changes only the arm, posed from the trunk
  // (solveArmReachPosed), so the tree's pass is not repeated per solve
  im.poseForCheck(q);
  const Eigen::Vector3d start = control::framePlacement(model, im.data, im.arm.hand_frame).translation();
  out.distance = (goal - start).norm();
  // 1. beyond the arm's length of the shoulder no solve can get there
  if (!control::withinArmLength(model, im.data, im.arm, im.def.ik, goal)) {
    out.residual = out.distance;
    out.q_goal = q;
    return out;  // OutOfReach, goal_reachable false
  }
  // 2. the straight path, posed point by point; its last point is the goal, so a reachable
  // candidate costs no solve of its own for the goal (the path's solves are short steps,
  // warm-started from the last; docs/hand.md sec. 8). On a failure the direct solve from q
  // says whether the goal itself is in the arm's workspace (goal_reachable; if not, the verdict
  // is OutOfReach, whatever stopped the path); only failures pay for it.
  auto failed = [&](ReachVerdict verdict, double path_residual) {
    const control::ArmReachResult at_goal = control::solveArmReachPosed(model, im.data, im.arm, im.def.ik, q, goal);
    out.verdict = at_goal.reached ? verdict : ReachVerdict::OutOfReach;
    out.goal_reachable = at_goal.reached;
    out.residual = at_goal.reached ? path_residual : at_goal.residual;
    out.q_goal = at_goal.q;
    return out;
  };
  Eigen::VectorXd q_k = q;
  for (int k = 1; k <= im.def.path_samples; ++k) {
    const double s = static_cast<double>(k) / im.def.path_samples;
    const control::ArmReachResult step =
        control::solveArmReachPosed(model, im.data, im.arm, im.def.ik, q_k, start + s * (goal - start));
    // the straight path leaves the arm's workspace
    if (!step.reached) return failed(ReachVerdict::OutOfReach, step.residual);
    q_k = step.q;
    im.placeArmShapes();
    const ReachVerdict v = im.collidesPosed();
    if (v != ReachVerdict::Reachable) return failed(v, step.residual);
    out.residual = step.residual;
  }
  out.goal_reachable = true;
  out.q_goal = q_k;
  out.verdict = ReachVerdict::Reachable;
  return out;
}

}  // namespace pushsim::engine
