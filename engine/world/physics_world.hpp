#pragma once
// The Bullet simulation of one robot beside a wall: a btMultiBodyDynamicsWorld in double
// precision built from a control::Model. State goes in and out in the Model's conventions
// (control/model/model.hpp), so nothing outside engine/world sees Bullet types.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "control/model/model.hpp"
#include "engine/world/contact_report.hpp"
#include "engine/world/world_def.hpp"

namespace pushsim::engine {

/// An external force on a body for the next step.
struct BodyForce {
  int body = 0;                                 // Model body index
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // application point [m]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // force [N]
  Eigen::Vector3d tau_W = Eigen::Vector3d::Zero();  // extra pure torque [N m]
};

class PhysicsWorld {
 public:
  /// Builds the world. The model must outlive the world.
  /// @throws std::invalid_argument naming the WorldDef field when the definition is invalid.
  PhysicsWorld(const control::Model& model, const WorldDef& def);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const control::Model& model() const { return model_; }
  const WorldDef& def() const { return def_; }

  /// Sets the robot state (q size nq, v size nv) and clears contact caches.
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// Reads the robot state into q (nq) and v (nv); no allocation when they are sized.
  void getState(Eigen::VectorXd& q, Eigen::VectorXd& v) const;

  /// Joint torques [N m] (size nj) held constant over the next step and all its substeps.
  void setJointTorques(const Eigen::VectorXd& tau);
  /// Adds an external force for the next step only.
  void addBodyForce(const BodyForce& force);

  /// The friction coefficient of body `body`'s contacts, as a factor on the surface's (Bullet
  /// multiplies the two bodies' values; a body is built with 1, so the surface's value rules):
  /// 0.1 under a foot is ice. Contacts take it at the next collision pass.
  /// @throws std::invalid_argument on a bad body, a body without a collider, or a factor < 0.
  void setBodyFriction(int body, double factor);

  /// Adds `mass` [kg] to body `body` at its centre of mass, its inertia scaled with its mass
  /// (a payload shaped like the link); a negative mass takes it off again. The Model the
  /// controllers use does not change: they meet the payload as a disturbance.
  /// @throws std::invalid_argument on a bad body or when the body's mass would not stay > 0.
  void addBodyMass(int body, double mass);

  /// Advances the simulation by def().dt and refreshes contacts().
  void step();

  /// Simulated time: the number of periods stepped times dt [s].
  double time() const { return static_cast<double>(steps_) * def_.dt; }
  /// What time() will read after the next step() [s]. Not time() + dt, which can be an ulp
  /// later (0.175 + 0.001 > 0.176): a push that starts at a tick's time would then act on a
  /// sliver of the tick before it, in a replay of a push made at that tick and not in the run.
  double timeAfterStep() const { return static_cast<double>(steps_ + 1) * def_.dt; }
  const ContactReport& contacts() const { return contacts_; }

  /// World pose of a Model body frame (the URDF link frame of the body).
  Eigen::Isometry3d bodyPose(int body) const;
  /// Total centre of mass of the robot [m], from Bullet's link poses.
  Eigen::Vector3d centerOfMass() const;

  /// Bullet's own forward dynamics without contacts or joint limits: the generalized
  /// acceleration dv/dt (Model conventions, size nv) for state (q, v), joint torques tau and
  /// external forces, computed by Bullet's articulated-body algorithm. The world state is
  /// restored afterwards. For cross-checks of control/model against Bullet.
  Eigen::VectorXd bulletForwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                        const Eigen::VectorXd& tau,
                                        const std::vector<BodyForce>& forces = {});

  struct Impl;

 private:
  const control::Model& model_;
  WorldDef def_;
  std::unique_ptr<Impl> impl_;
  long steps_ = 0;
  ContactReport contacts_;
};

/// Checks a WorldDef. @throws std::invalid_argument naming the field.
void validateWorldDef(const WorldDef& def);

}  // namespace pushsim::engine
