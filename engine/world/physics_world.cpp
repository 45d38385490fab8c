#include "engine/world/physics_world.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/world/bullet_convert.hpp"
#include "engine/world/contact_summary.hpp"

namespace pushsim::engine {
namespace {

// collision groups: the robot collides with the environment, never with itself
constexpr int kRobotGroup = 1 << 0;
constexpr int kStaticGroup = 1 << 1;

// a body frame B and Bullet's link frame L (at the CoM, along principal axes of inertia)
Eigen::Isometry3d principalFrame(const control::SpatialInertia& inertia, Eigen::Vector3d& moments) {
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.translation() = inertia.p_BCom;
  const Eigen::Matrix3d& I = inertia.I_Com;
  const double off_diagonal = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off_diagonal <= 1e-12 * I.trace()) {
    moments = I.diagonal();
    return X_BL;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  moments = eig.eigenvalues();
  X_BL.linear() = R;
  return X_BL;
}

void requireFinite(bool ok, const char* field) {
  if (!ok) throw std::invalid_argument(std::string("world definition: ") + field);
}

}  // namespace

void validateWorldDef(const WorldDef& def) {
  requireFinite(std::isfinite(def.dt) && def.dt > 0.0, "dt must be a positive period [s]");
  requireFinite(def.substeps >= 1 && def.substeps <= 100, "substeps must be in 1..100");
  requireFinite(def.solver_iterations >= 1 && def.solver_iterations <= 1000,
                "solver_iterations must be in 1..1000");
  requireFinite(def.gravity_W.allFinite(), "gravity must be finite [m/s^2]");
  requireFinite(std::isfinite(def.collision_margin) && def.collision_margin >= 0.0 &&
                    def.collision_margin < 0.05,
                "collision_margin must be in [0, 0.05) m");
  requireFinite(std::isfinite(def.ground.friction) && def.ground.friction >= 0.0,
                "ground.friction must be >= 0");
  requireFinite(std::isfinite(def.ground.restitution) && def.ground.restitution >= 0.0 &&
                    def.ground.restitution <= 1.0,
                "ground.restitution must be in [0, 1]");
  if (def.wall.enabled) {
    requireFinite(def.wall.p_WCenter.allFinite() && std::isfinite(def.wall.yaw),
                  "wall.position and wall.yaw must be finite");
    requireFinite(def.wall.size.allFinite() && (def.wall.size.array() > 0.0).all(),
                  "wall.size must be positive [m]");
    requireFinite(std::isfinite(def.wall.friction) && def.wall.friction >= 0.0,
                  "wall.friction must be >= 0");
  }
  for (const ContactPointDef& c : def.contact_points) {
    requireFinite(c.p_W.allFinite() && c.normal_W.allFinite() && c.normal_W.norm() > 1e-9,
                  "contact point positions and normals must be finite, normals non-zero");
    requireFinite(std::isfinite(c.friction) && c.friction >= 0.0,
                  "contact point friction must be >= 0");
  }
  requireFinite(!def.left_sole_frame.empty() && !def.right_sole_frame.empty(),
                "left_sole_frame and right_sole_frame must name frames");
}

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> robot;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<btEmptyShape> empty_shape = std::make_unique<btEmptyShape>();  // shapeless links' colliders
  std::unique_ptr<btCollisionObject> ground;
  std::unique_ptr<btCollisionObject> wall;

  std::vector<Eigen::Isometry3d> X_BL;  // body frame -> Bullet link frame, per body
  std::vector<Eigen::Isometry3d> X_WB;  // cached body poses, refreshed after every change
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v3;
  btAlignedObjectArray<btMatrix3x3> scratch_m;

  Eigen::VectorXd tau;                // joint torques held over the next period [N m]
  std::vector<BodyForce> forces;      // external forces for the next period
  int left_foot = -1;
  int right_foot = -1;
  int substeps = 1;
  ContactReport* report = nullptr;
  double inv_substeps = 1.0;
  bool rigid_friction_anchors = true;
  std::vector<char> slipped;  // per body, scratch of reanchorSlippingBodies()

  Impl() : config() {}

  void applyLoads();

  int bodyOf(const btCollisionObject* object) const {
    const auto* collider = btMultiBodyLinkCollider::upcast(object);
    if (collider == nullptr || collider->m_multiBody != robot.get()) return -1;
    return collider->m_link + 1;
  }

  void refreshPoses() {
    robot->forwardKinematics(scratch_q, scratch_v);
    X_WB[0] = toEigen(robot->getBaseWorldTransform()) * X_BL[0].inverse();
    for (int i = 0; i < robot->getNumLinks(); ++i) {
      X_WB[i + 1] = toEigen(robot->getLink(i).m_cachedWorldTransform) * X_BL[i + 1].inverse();
    }
  }

  // called by Bullet after every substep: averages contact forces over the period
  void collectContacts(double substep_dt) {
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      int body = bodyOf(a);
      const btCollisionObject* other = b;
      double sign = 1.0;  // Bullet's normal points from B to A; it pushes A
      if (body < 0) {
        body = bodyOf(b);
        other = a;
        sign = -1.0;
      }
      if (body < 0) continue;
      const ContactSurface surface =
          other == wall.get() ? ContactSurface::Wall : ContactSurface::Ground;
      if (other != wall.get() && other != ground.get()) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& pt = manifold->getContactPoint(p);
        if (pt.getDistance() > manifold->getContactProcessingThreshold()) continue;
        const Eigen::Vector3d normal = sign * toEigen(pt.m_normalWorldOnB);
        const Eigen::Vector3d impulse =
            pt.m_appliedImpulse * normal +
            sign * (pt.m_appliedImpulseLateral1 * toEigen(pt.m_lateralFrictionDir1) +
                    pt.m_appliedImpulseLateral2 * toEigen(pt.m_lateralFrictionDir2));
        ContactPoint c;
        c.body = body;
        c.surface = surface;
        c.p_W = toEigen(sign > 0 ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
        c.normal_W = normal;
        c.f_W = impulse / substep_dt * inv_substeps;
        c.normal_force = c.f_W.dot(normal);
        c.tangential_force = (c.f_W - c.normal_force * normal).norm();
        report->points.push_back(c);
      }
    }
  }

  // Bullet keeps the friction anchor of each contact point (where it first touched, held at
  // the position level) while that point's friction impulse stays inside the Coulomb cone, and
  // re-anchors the one point once it leaves the cone. A foot that slips at one corner and sticks
  // at the others is then left with anchors of different placements of the same rigid body:
  // their offsets are no rigid motion, so the solver holds internal friction forces between the
  // corners (120-240 N, against a net 4-15 N, after the one-foot recovery of
  // scenarios/lqr_push_sideways.yaml). When the load shifts off such a corner its friction
  // reaches the cone exactly; there Bullet's keep-or-replace test (a strict > on equal numbers)
  // flips with rounding, the anchor is dropped and re-made on alternate steps, and the feet's
  // forces, the ZMP and the controller's torques alternate tick to tick (docs/lqr.md). With
  // rigid_friction_anchors, a point at or past the cone re-anchors every ground contact of its
  // body at the body's present placement, so that the anchors always describe one placement.
  void reanchorSlippingBodies() {
    const int manifolds = dispatcher.getNumManifolds();
    std::fill(slipped.begin(), slipped.end(), 0);
    bool any = false;
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const int body = groundContactBody(*manifold);
      if (body < 0) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& pt = manifold->getContactPoint(p);
        if (!(pt.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) || !(pt.m_appliedImpulse > 0)) continue;
        const double cone = pt.m_combinedFriction * pt.m_appliedImpulse;
        const double lateral = pt.m_appliedImpulseLateral1 * pt.m_appliedImpulseLateral1 +
                               pt.m_appliedImpulseLateral2 * pt.m_appliedImpulseLateral2;
        if (lateral >= (1.0 - 1e-9) * cone * cone) {
          slipped[body] = 1;
          any = true;
        }
      }
    }
    if (!any) return;
    for (int m = 0; m < manifolds; ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const int body = groundContactBody(*manifold);
      if (body < 0 || !slipped[body]) continue;
      const bool robot_is_a = bodyOf(manifold->getBody0()) >= 0;
      const btTransform& tr_A = manifold->getBody0()->getWorldTransform();
      const btTransform& tr_B = manifold->getBody1()->getWorldTransform();
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        btManifoldPoint& pt = manifold->getContactPoint(p);
        const btVector3 p_A = tr_A(pt.m_localPointA);
        const btVector3 p_B = tr_B(pt.m_localPointB);
        const btVector3& n = pt.m_normalWorldOnB;
        btVector3 offset = p_A - p_B;  // the anchor's tangential offset
        offset -= n * n.dot(offset);
        pt.m_positionWorldOnA = robot_is_a ? p_A : p_A - offset;
        pt.m_positionWorldOnB = robot_is_a ? p_B + offset : p_B;
        // the ground's point moves under the robot's
        if (robot_is_a) {
          pt.m_localPointB = tr_B.invXform(pt.m_positionWorldOnB);
        } else {
          pt.m_localPointA = tr_A.invXform(pt.m_positionWorldOnA);
        }
      }
    }
  }

  // the robot body of a manifold between the robot and the ground, or -1
  int groundContactBody(const btPersistentManifold& manifold) const {
    const int a = bodyOf(manifold.getBody0());
    const int b = bodyOf(manifold.getBody1());
    if (a >= 0 && manifold.getBody1() == ground.get()) return a;
    if (b >= 0 && manifold.getBody0() == ground.get()) return b;
    return -1;
  }

  static void tickCallback(btDynamicsWorld* world, btScalar substep_dt) {
    Impl& im = *static_cast<Impl*>(world->getWorldUserInfo());
    im.collectContacts(substep_dt);
    if (im.rigid_friction_anchors) im.reanchorSlippingBodies();
  }
};

PhysicsWorld::PhysicsWorld(const control::Model& model, const WorldDef& def)
    : model_(model), def_(def), impl_(std::make_unique<Impl>()) {
  validateWorldDef(def_);
  Impl& im = *impl_;
  im.config.setPlaneConvexMultipointIterations();  // flat feet get several contact points
  im.world = std::make_unique<btMultiBodyDynamicsWorld>(&im.dispatcher, &im.broadphase,
                                                        &im.solver, &im.config);
  im.world->setGravity(toBullet(def_.gravity_W));
  im.world->getSolverInfo().m_numIterations = def_.solver_iterations;
  im.world->setInternalTickCallback(&Impl::tickCallback, &im, false);
  im.substeps = def_.substeps;
  im.inv_substeps = 1.0 / def_.substeps;
  im.report = &contacts_;
  im.rigid_friction_anchors = def_.rigid_friction_anchors;
  im.slipped.assign(model_.bodies.size(), 0);

  const int left = model_.findFrame(def_.left_sole_frame);
  const int right = model_.findFrame(def_.right_sole_frame);
  if (left < 0 || right < 0) {
    throw std::invalid_argument("world definition: sole frames '" + def_.left_sole_frame +
                                "' / '" + def_.right_sole_frame + "' not in model " +
                                model_.source);
  }
  im.left_foot = model_.frames[left].body;
  im.right_foot = model_.frames[right].body;
  contacts_.left_foot.body = im.left_foot;
  contacts_.right_foot.body = im.right_foot;

  // the robot: one Bullet link per Model body, in the same order
  const int nb = static_cast<int>(model_.bodies.size());
  im.X_BL.resize(nb);
  im.X_WB.assign(nb, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> moments(nb);
  for (int b = 0; b < nb; ++b) im.X_BL[b] = principalFrame(model_.bodies[b].inertia, moments[b]);

  im.robot = std::make_unique<btMultiBody>(nb - 1, model_.bodies[0].inertia.mass,
                                           toBullet(moments[0]), false, false);
  for (int b = 1; b < nb; ++b) {
    const control::Body& body = model_.bodies[b];
    const Eigen::Isometry3d& X_PLp = im.X_BL[body.parent];
    const Eigen::Isometry3d& X_BLb = im.X_BL[b];
    // pose of this link frame in the parent link frame at zero joint angle
    const Eigen::Isometry3d X_LpLb = X_PLp.inverse() * body.X_PB * X_BLb;
    const Eigen::Vector3d parent_com_to_pivot =
        X_PLp.linear().transpose() * (body.X_PB.translation() - X_PLp.translation());
    const Eigen::Vector3d pivot_to_com = X_BLb.linear().transpose() * X_BLb.translation();
    const Eigen::Vector3d axis_L = X_BLb.linear().transpose() * body.axis_B;
    im.robot->setupRevolute(b - 1, body.inertia.mass, toBullet(moments[b]), body.parent - 1,
                            toBulletQuat(Eigen::Matrix3d(X_LpLb.linear().transpose())),
                            toBullet(axis_L), toBullet(parent_com_to_pivot),
                            toBullet(pivot_to_com), true);
  }
  im.robot->finalizeMultiDof();
  im.robot->setLinearDamping(0.0);  // Bullet's default 0.04 would be hidden damping
  im.robot->setAngularDamping(0.0);
  im.robot->setCanSleep(false);
  im.robot->setHasSelfCollision(false);
  im.robot->setUseGyroTerm(true);
  im.robot->setMaxCoordinateVelocity(1e3);
  im.world->addMultiBody(im.robot.get(), kRobotGroup, kStaticGroup);

  // collision shapes of each body, in its Bullet link frame
  std::vector<btCompoundShape*> compounds(nb, nullptr);
  for (const control::Geometry& g : model_.collisions) {
    std::unique_ptr<btCollisionShape> shape;
    switch (g.shape.type) {
      case control::Shape::Type::Box:
        shape = std::make_unique<btBoxShape>(toBullet(0.5 * g.shape.size));
        break;
      case control::Shape::Type::Sphere:
        shape = std::make_unique<btSphereShape>(g.shape.size.x());
        break;
      case control::Shape::Type::Cylinder:
        shape = std::make_unique<btCylinderShapeZ>(
            btVector3(g.shape.size.x(), g.shape.size.x(), 0.5 * g.shape.size.y()));
        break;
      case control::Shape::Type::Mesh:
        throw std::invalid_argument(model_.source + ": link '" + g.link +
                                    "': mesh collision geometry is not supported; use "
                                    "boxes, spheres and cylinders");
    }
    shape->setMargin(def_.collision_margin);
    if (compounds[g.body] == nullptr) {
      auto compound = std::make_unique<btCompoundShape>();
      compounds[g.body] = compound.get();
      im.shapes.push_back(std::move(compound));
    }
    compounds[g.body]->addChildShape(toBullet(im.X_BL[g.body].inverse() * g.X_BG), shape.get());
    im.shapes.push_back(std::move(shape));
  }
  for (int b = 0; b < nb; ++b) {
    if (compounds[b] == nullptr) {
      if (b == 0) continue;
      // a link without shapes still needs a collider: Bullet solves a multibody constraint in
      // the island of its links' colliders, and without one the link's joint limit is never
      // solved (the torso, the hips, the ankles' pitch and the shoulders turned through their
      // stops). An empty shape that collides with nothing (mask 0) gives it the island
      auto collider = std::make_unique<btMultiBodyLinkCollider>(im.robot.get(), b - 1);
      collider->setCollisionShape(im.empty_shape.get());
      im.world->addCollisionObject(collider.get(), kRobotGroup, 0);
      im.robot->getLink(b - 1).m_collider = collider.get();
      im.colliders.push_back(std::move(collider));
      continue;
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(im.robot.get(), b - 1);
    collider->setCollisionShape(compounds[b]);
    collider->setFriction(1.0);  // Bullet multiplies frictions: the surface's value rules
    collider->setRestitution(1.0);
    im.world->addCollisionObject(collider.get(), kRobotGroup, kStaticGroup);
    if (b == 0) {
      im.robot->setBaseCollider(collider.get());
    } else {
      im.robot->getLink(b - 1).m_collider = collider.get();
    }
    im.colliders.push_back(std::move(collider));
  }

  // joint limits, enforced by Bullet's constraint solver
  for (int b = 1; b < nb; ++b) {
    const control::JointLimits& lim = model_.bodies[b].limits;
    if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper)) continue;
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(im.robot.get(), b - 1, lim.lower,
                                                                lim.upper);
    im.world->addMultiBodyConstraint(c.get());
    im.limits.push_back(std::move(c));
  }

  // the environment
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  im.ground = std::make_unique<btCollisionObject>();
  im.ground->setCollisionShape(plane.get());
  im.ground->setFriction(def_.ground.friction);
  im.ground->setRestitution(def_.ground.restitution);
  // friction anchors keep a sticking contact point where it first touched and correct its
  // drift at the position level; without them the velocity-level friction of 10 solver
  // iterations lets standing feet creep by about 0.7 mm/s
  im.ground->setCollisionFlags(im.ground->getCollisionFlags() |
                               btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  im.world->addCollisionObject(im.ground.get(), kStaticGroup, kRobotGroup);
  im.shapes.push_back(std::move(plane));
  if (def_.wall.enabled) {
    auto box = std::make_unique<btBoxShape>(toBullet(0.5 * def_.wall.size));
    box->setMargin(def_.collision_margin);
    im.wall = std::make_unique<btCollisionObject>();
    im.wall->setCollisionShape(box.get());
    Eigen::Isometry3d X_WWall = Eigen::Isometry3d::Identity();
    X_WWall.translation() = def_.wall.p_WCenter;
    X_WWall.linear() = Eigen::AngleAxisd(def_.wall.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    im.wall->setWorldTransform(toBullet(X_WWall));
    im.wall->setFriction(def_.wall.friction);
    im.wall->setRestitution(0.0);
    im.wall->setCollisionFlags(im.wall->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    im.world->addCollisionObject(im.wall.get(), kStaticGroup, kRobotGroup);
    im.shapes.push_back(std::move(box));
  }

  contacts_.points.reserve(256);
  im.forces.reserve(16);
  im.tau = Eigen::VectorXd::Zero(model_.nj);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.nq);
  q[6] = 1.0;
  setState(q, Eigen::VectorXd::Zero(model_.nv));
}

PhysicsWorld::~PhysicsWorld() {
  Impl& im = *impl_;
  for (auto& c : im.limits) im.world->removeMultiBodyConstraint(c.get());
  for (auto& c : im.colliders) im.world->removeCollisionObject(c.get());
  im.world->removeCollisionObject(im.ground.get());
  if (im.wall) im.world->removeCollisionObject(im.wall.get());
  im.world->removeMultiBody(im.robot.get());
}

void PhysicsWorld::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (q.size() != model_.nq || v.size() != model_.nv || !q.allFinite() || !v.allFinite()) {
    throw std::invalid_argument("PhysicsWorld::setState: q and v must be finite, of sizes nq " +
                                std::to_string(model_.nq) + " and nv " + std::to_string(model_.nv));
  }
  Impl& im = *impl_;
  const Eigen::Quaterniond quat_WB = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
  const Eigen::Matrix3d R_WB = quat_WB.toRotationMatrix();
  const Eigen::Isometry3d& X_BL0 = im.X_BL[0];
  const Eigen::Matrix3d R_WL = R_WB * X_BL0.linear();
  const Eigen::Vector3d p_WCom = q.head<3>() + R_WB * X_BL0.translation();
  im.robot->setBasePos(toBullet(p_WCom));
  im.robot->setWorldToBaseRot(toBulletQuat(Eigen::Matrix3d(R_WL.transpose())));
  // v_B is the velocity of the base origin; Bullet wants that of the base CoM, in world axes
  const Eigen::Vector3d w_W = R_WB * v.segment<3>(3);
  const Eigen::Vector3d v_WOrigin = R_WB * v.head<3>();
  im.robot->setBaseVel(toBullet(v_WOrigin + w_W.cross(R_WB * X_BL0.translation())));
  im.robot->setBaseOmega(toBullet(w_W));
  for (int j = 0; j < model_.nj; ++j) {
    im.robot->setJointPos(j, q[7 + j]);
    im.robot->setJointVel(j, v[6 + j]);
  }
  im.robot->updateCollisionObjectWorldTransforms(im.scratch_q, im.scratch_v);
  im.refreshPoses();
}

void PhysicsWorld::getState(Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  const Impl& im = *impl_;
  q.resize(model_.nq);
  v.resize(model_.nv);
  const Eigen::Isometry3d& X_WB = im.X_WB[0];
  const Eigen::Quaterniond quat_WB(X_WB.linear());
  q.head<3>() = X_WB.translation();
  q.segment<4>(3) = quat_WB.coeffs();
  const Eigen::Matrix3d R_BW = X_WB.linear().transpose();
  const Eigen::Vector3d w_W = toEigen(im.robot->getBaseOmega());
  const Eigen::Vector3d v_WCom = toEigen(im.robot->getBaseVel());
  const Eigen::Vector3d r_W = X_WB.linear() * im.X_BL[0].translation();
  v.head<3>() = R_BW * (v_WCom - w_W.cross(r_W));
  v.segment<3>(3) = R_BW * w_W;
  for (int j = 0; j < model_.nj; ++j) {
    q[7 + j] = im.robot->getJointPos(j);
    v[6 + j] = im.robot->getJointVel(j);
  }
}

void PhysicsWorld::setJointTorques(const Eigen::VectorXd& tau) {
  if (tau.size() != model_.nj || !tau.allFinite()) {
    throw std::invalid_argument("PhysicsWorld::setJointTorques: tau must be finite, of size nj " +
                                std::to_string(model_.nj));
  }
  impl_->tau = tau;
}

void PhysicsWorld::addBodyForce(const BodyForce& force) {
  if (force.body < 0 || force.body >= static_cast<int>(model_.bodies.size()) ||
      !force.p_W.allFinite() || !force.f_W.allFinite() || !force.tau_W.allFinite()) {
    throw std::invalid_argument("PhysicsWorld::addBodyForce: invalid body or non-finite force");
  }
  impl_->forces.push_back(force);
}

void PhysicsWorld::Impl::applyLoads() {
  for (int j = 0; j < robot->getNumLinks(); ++j) robot->getLink(j).m_jointTorque[0] = tau[j];
  for (const BodyForce& f : forces) {
    // Bullet takes forces at the link CoM: move the force there, adding its moment
    const Eigen::Vector3d p_WCom = X_WB[f.body] * X_BL[f.body].translation();
    const Eigen::Vector3d torque = (f.p_W - p_WCom).cross(f.f_W) + f.tau_W;
    if (f.body == 0) {
      robot->addBaseForce(toBullet(f.f_W));
      robot->addBaseTorque(toBullet(torque));
    } else {
      robot->addLinkForce(f.body - 1, toBullet(f.f_W));
      robot->addLinkTorque(f.body - 1, toBullet(torque));
    }
  }
}

void PhysicsWorld::setBodyFriction(int body, double factor) {
  Impl& im = *impl_;
  const int nb = static_cast<int>(model_.bodies.size());
  if (body < 0 || body >= nb) throw std::invalid_argument("PhysicsWorld::setBodyFriction: no body " + std::to_string(body));
  if (!(std::isfinite(factor) && factor >= 0.0)) {
    throw std::invalid_argument("PhysicsWorld::setBodyFriction: the factor must be finite and >= 0");
  }
  btMultiBodyLinkCollider* c = body == 0 ? im.robot->getBaseCollider() : im.robot->getLink(body - 1).m_collider;
  if (c == nullptr || c->getCollisionShape() == im.empty_shape.get()) {
    throw std::invalid_argument("PhysicsWorld::setBodyFriction: body '" + model_.bodies[static_cast<size_t>(body)].name +
                                "' has no collision shape");
  }
  c->setFriction(factor);
  // the points already in contact keep their combined friction: with friction anchors Bullet
  // keeps a sticking point instead of replacing it, so the new value would wait for a slip that
  // the old friction prevents. Bullet's rule (btManifoldResult): the product, clamped at 10
  for (int m = 0; m < im.dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = im.dispatcher.getManifoldByIndexInternal(m);
    if (manifold->getBody0() != c && manifold->getBody1() != c) continue;
    const btScalar combined =
        std::clamp(manifold->getBody0()->getFriction() * manifold->getBody1()->getFriction(), btScalar(-10), btScalar(10));
    for (int p = 0; p < manifold->getNumContacts(); ++p) manifold->getContactPoint(p).m_combinedFriction = combined;
  }
}

void PhysicsWorld::addBodyMass(int body, double mass) {
  Impl& im = *impl_;
  const int nb = static_cast<int>(model_.bodies.size());
  if (body < 0 || body >= nb) throw std::invalid_argument("PhysicsWorld::addBodyMass: no body " + std::to_string(body));
  const btScalar m = body == 0 ? im.robot->getBaseMass() : im.robot->getLinkMass(body - 1);
  const btVector3 I = body == 0 ? im.robot->getBaseInertia() : im.robot->getLinkInertia(body - 1);
  const double m_new = m + mass;
  if (!(std::isfinite(m_new) && m_new > 0.0)) {
    throw std::invalid_argument("PhysicsWorld::addBodyMass: body '" + model_.bodies[static_cast<size_t>(body)].name +
                                "' would weigh " + std::to_string(m_new) + " kg");
  }
  const btVector3 I_new = I * (m_new / m);
  if (body == 0) {
    im.robot->setBaseMass(m_new);
    im.robot->setBaseInertia(I_new);
  } else {
    im.robot->getLink(body - 1).m_mass = m_new;
    im.robot->getLink(body - 1).m_inertiaLocal = I_new;
  }
}

void PhysicsWorld::step() {
  Impl& im = *impl_;
  contacts_.points.clear();
  const double h = def_.dt / def_.substeps;
  // one Bullet call per substep of exactly h: Bullet's own substepping accumulates time and
  // can round to one step fewer; it also clears applied loads after every call
  for (int s = 0; s < def_.substeps; ++s) {
    im.applyLoads();
    im.world->stepSimulation(h, 0, h);
    if (s + 1 < def_.substeps) im.refreshPoses();
  }
  im.robot->clearForcesAndTorques();
  im.forces.clear();
  ++steps_;
  im.refreshPoses();
  summarizeContacts(contacts_, im.left_foot, im.right_foot);
}

Eigen::Isometry3d PhysicsWorld::bodyPose(int body) const { return impl_->X_WB.at(body); }

Eigen::Vector3d PhysicsWorld::centerOfMass() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    sum += model_.bodies[b].inertia.mass * (impl_->X_WB[b] * impl_->X_BL[b].translation());
  }
  return sum / model_.total_mass;
}

Eigen::VectorXd PhysicsWorld::bulletForwardDynamics(const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& v,
                                                    const Eigen::VectorXd& tau,
                                                    const std::vector<BodyForce>& forces) {
  Impl& im = *impl_;
  Eigen::VectorXd q_saved, v_saved;
  getState(q_saved, v_saved);
  setState(q, v);
  im.robot->clearForcesAndTorques();
  const Eigen::VectorXd tau_saved = im.tau;
  const std::vector<BodyForce> forces_saved = im.forces;
  setJointTorques(tau);
  im.forces = forces;
  im.applyLoads();
  // the dynamics world adds gravity as forces at the link CoMs before each step; so do we
  const btVector3 g = toBullet(def_.gravity_W);
  im.robot->addBaseForce(im.robot->getBaseMass() * g);
  for (int i = 0; i < im.robot->getNumLinks(); ++i) {
    im.robot->addLinkForce(i, im.robot->getLinkMass(i) * g);
  }

  // Bullet's velocity layout: base omega (world), base CoM velocity (world), joint rates
  const int n = 6 + model_.nj;
  Eigen::VectorXd before(n), after(n);
  for (int i = 0; i < n; ++i) before[i] = im.robot->getVelocityVector()[i];
  // Bullet adds h * qdd to the velocities (clamped at the coordinate speed limit): a short
  // h keeps them far from the clamp, and (v1 - v0) / h loses only ~|v| eps / h
  constexpr double h = 1e-4;
  im.robot->computeAccelerationsArticulatedBodyAlgorithmMultiDof(h, im.scratch_r, im.scratch_v3,
                                                                 im.scratch_m, false, false, false);
  for (int i = 0; i < n; ++i) after[i] = im.robot->getVelocityVector()[i];
  const Eigen::VectorXd acc = (after - before) / h;

  // to Model conventions: v_B = R^T (v_Com - w x r), w_B = R^T w
  const Eigen::Matrix3d R_WB = im.X_WB[0].linear();
  const Eigen::Vector3d r_W = R_WB * im.X_BL[0].translation();
  const Eigen::Vector3d w_W = before.head<3>();
  const Eigen::Vector3d w_B = R_WB.transpose() * w_W;
  const Eigen::Vector3d wdot_W = acc.head<3>();
  const Eigen::Vector3d u_W = before.segment<3>(3) - w_W.cross(r_W);
  const Eigen::Vector3d udot_W = acc.segment<3>(3) - wdot_W.cross(r_W) - w_W.cross(w_W.cross(r_W));
  Eigen::VectorXd vdot(model_.nv);
  vdot.head<3>() = R_WB.transpose() * udot_W - w_B.cross(R_WB.transpose() * u_W);
  vdot.segment<3>(3) = R_WB.transpose() * wdot_W;
  vdot.tail(model_.nj) = acc.tail(model_.nj);

  im.robot->clearForcesAndTorques();
  im.tau = tau_saved;
  im.forces = forces_saved;
  setState(q_saved, v_saved);
  return vdot;
}

}  // namespace pushsim::engine
