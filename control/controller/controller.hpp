#pragma once
// The interface every balance controller implements: sensors in, desired torques and named
// telemetry out. Nothing here knows about logs, GUIs or the simulator (DESIGN.md).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/controller/param_spec.hpp"
#include "control/controller/reference_motion.hpp"
#include "control/model/model.hpp"
#include "control/walking/footstep_checks.hpp"

namespace pushsim::control {

struct WalkingPlanView;  // control/walking/walking_plan_view.hpp
struct FootstepPlan;     // control/walking/footstep_plan.hpp

/// What the robot senses at one control tick, after the sensing model.
struct Sensors {
  double t = 0.0;       // time [s]
  Eigen::VectorXd q;    // generalized position estimate (Model conventions), size nq
  Eigen::VectorXd v;    // generalized velocity estimate, size nv
  double left_foot_normal_force = 0.0;   // vertical ground force under the left sole [N]
  double right_foot_normal_force = 0.0;  // [N]
  // per ControllerContext::contacts: the arm that reaches it now (0 left, 1 right, -1 none)
  // and that palm's straight travel to it [m]; empty when nobody checks (app/runner's
  // contact reach, every 0.1 s)
  std::vector<int> contact_reach_arm;
  std::vector<double> contact_reach_distance;
  // the wall's force on each hand, world axes [N]
  Eigen::Vector3d left_hand_wall_force_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_hand_wall_force_W = Eigen::Vector3d::Zero();
  // centre of pressure under each sole (foot force/torque sensing), world frame; NaN when the
  // foot does not touch the ground [m]
  Eigen::Vector3d left_foot_cop_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d right_foot_cop_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// What the controller asks of the joints.
struct Command {
  Eigen::VectorXd tau;  // desired joint torques, joint order, size nj [N m]
};

/// Named scalar signals a controller publishes every tick. Names are fixed when the
/// controller is built, so logging and plotting bind to them once.
struct Telemetry {
  std::vector<std::string> names;
  Eigen::VectorXd values;
  std::string state;  // short human-readable controller state, e.g. "balancing"

  /// Registers a signal at construction time; returns its index.
  int add(std::string name) {
    names.push_back(std::move(name));
    values.conservativeResize(static_cast<Eigen::Index>(names.size()));
    values[values.size() - 1] = 0.0;
    return static_cast<int>(names.size()) - 1;
  }
};

/// The state-feedback gains a controller uses now: tau = tau0 - K [q [-] q_ref; v - v_ref]
/// (nj x 2nv, model.hpp's layouts), and which design they are. K is null for controllers
/// without such a matrix; the pointer changes whenever the gains do.
struct GainsInUse {
  const Eigen::MatrixXd* K = nullptr;
  std::string_view label;  // e.g. "double support", a gain set's pose
};

/// What every controller is built from.
struct ControllerContext {
  const Model* model = nullptr;
  Eigen::VectorXd q_ref;  // the posture to hold, size nq
  double dt = 1e-3;       // control period [s]
  bool left_support = true;   // feet on the ground in the reference posture
  bool right_support = true;
  std::string left_sole_frame = "l_sole";   // flat-foot contact frames
  std::string right_sole_frame = "r_sole";
  std::vector<JointMotion> motions;  // scripted motions of q_ref (reference_motion.hpp)
  // how the controller reads the joints (filters, finite differences); designs that are
  // checked in the sampled loop (the LQR) include it
  JointSensingDef joint_sensing = idealJointSensingDef();
  // the hydraulic torque loop between the controller and the joints, if any (nullopt: an
  // ideal torque source); the LQR's sampled check runs through it
  std::optional<TorqueLoopDef> torque_loop;
  // the footsteps of a walking controller (the scenario's gait section); nullptr: stand
  std::shared_ptr<const FootstepPlan> walking_plan;
  // where a step may land, for a controller that places its own steps (the MPC): the wall's
  // face on the robot's side, if there is a wall, the least distance of a sole origin from it
  // [m] and the reach from the stance foot (the gait section's, else the defaults)
  std::optional<WallLine> wall;
  double wall_clearance = 0.35;
  StepReachDef reach;
  // the wall's candidate hand contacts (thesis Fig. 5.1's spheres) and the hands
  struct HandContactPoint {
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();        // on the wall's face [m]
    Eigen::Vector3d normal_W = Eigen::Vector3d::UnitY();  // out of the wall, unit
    double friction = 1.0;
  };
  std::vector<HandContactPoint> contacts;
  std::string left_hand_frame = "l_palm";
  std::string right_hand_frame = "r_palm";
  std::string trunk_frame = "chest";      // the upper body's frame (the ID-QP's torso task)
};

class Controller {
 public:
  /// Applies a prepared parameter change to the controller that prepared it. Cheap.
  using ParamUpdate = std::function<void(Controller&)>;

  virtual ~Controller() = default;
  virtual std::string_view type() const = 0;

  /// Live tuning, in two phases so that slow work (new LQR gains) runs off the physics
  /// thread. prepareParams may run on any thread while step() runs: it reads only what the
  /// controller was built from. Its result is applied between two ticks. A replayed session
  /// prepares and applies synchronously at the same tick, with the same result.
  /// `params` is complete (every key of the type's ParamSpecs).
  /// @throws std::invalid_argument on invalid parameters.
  virtual ParamUpdate prepareParams(const ParamValues& params) const = 0;
  /// One control tick. Must not allocate. cmd.tau is sized nj by the caller.
  virtual void step(const Sensors& sensors, Command& cmd) = 0;
  virtual const Telemetry& telemetry() const = 0;
  /// The plan of a walking controller (footsteps, ZMP and CoM references); nullptr for the
  /// balance controllers. Valid until the next step().
  virtual const WalkingPlanView* walkingPlan() const { return nullptr; }
  /// True if the controller reads Sensors::contact_reach_arm / contact_reach_distance: the
  /// app then runs the reach check every period (app/runner/contact_reach).
  virtual bool readsContactReach() const { return false; }
  /// The gains in use (see GainsInUse); none by default. Valid until the next step() or
  /// parameter update.
  virtual GainsInUse gainsInUse() const { return {}; }
  /// Replanning a walk (a gait changed live): checks `plan` against the walk so far and
  /// prepares its use; the result swaps it in between two ticks, the walk's state carrying
  /// on. Unlike prepareParams it reads that state, so call it between two ticks on the thread
  /// that steps the controller, and apply the result before the next tick.
  /// @throws std::invalid_argument "this controller does not walk" (the default), or, from a
  ///   walking controller, why the plan cannot replace the one in use (it contradicts a step
  ///   that has lifted off, or its timing does not match the walk so far).
  virtual ParamUpdate prepareWalkingPlan(std::shared_ptr<const FootstepPlan> plan) const {
    (void)plan;
    throw std::invalid_argument("this controller does not walk");
  }
};

}  // namespace pushsim::control
