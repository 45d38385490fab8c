#pragma once
// SimLoop: one fixed-rate tick = sense -> control -> actuate -> push -> step, shared by the
// headless CLI and the GUI. It owns the world and the controller of one scenario run.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/controller/controller.hpp"
#include "control/model/data.hpp"
#include "app/runner/contact_reach.hpp"
#include "app/runner/fault_injector.hpp"
#include "app/runner/walking_metrics.hpp"
#include "engine/scenario/scenario_def.hpp"
#include "engine/world/physics_world.hpp"

namespace pushsim::app {

/// Everything measured at the end of one tick, as plain data (logs, overlays, plots).
struct TickRecord {
  double t = 0.0;                 // time at the end of the tick [s]
  Eigen::VectorXd q, v;           // true state (Model conventions)
  Eigen::VectorXd tau_desired;    // controller output [N m]
  Eigen::VectorXd tau_applied;    // torque reaching the joints [N m]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();   // [m]
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();   // [m/s]
  // the sole frames of the left and right foot: origin [m] and tilt, the angle between the
  // sole's normal and the vertical [rad] (a foot rolling on an edge shows as tilt > 0)
  Eigen::Vector3d p_WLeftSole = Eigen::Vector3d::Zero(), p_WRightSole = Eigen::Vector3d::Zero();
  double left_sole_tilt = 0.0, right_sole_tilt = 0.0;
  Eigen::Vector3d push_force_W = Eigen::Vector3d::Zero();    // sum of pushes this tick [N]
  Eigen::Vector3d push_impulse_W = Eigen::Vector3d::Zero();  // sum delivered so far [N s]
  struct ActivePush {
    int index = 0;                                   // into Scenario::pushes
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   // application point [m]
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero();   // mean force over the tick [N]
  };
  std::vector<ActivePush> active_pushes;
  // wall time of this tick's controller step [s]: for the GUI's plot of it, never logged (the
  // logs are the same from run to run)
  double controller_seconds = 0.0;
};

// EventFailed: a scenario event's change could not be applied (a redesign that fails); the
// run ends before that tick, as the file asked for something it cannot be
// Interrupted: a run stopped early by a signal (app/runner/interrupt.hpp); SimLoop itself never
// reports it, the loop that runs it does
enum class RunStatus { Running, Completed, Fell, NumericalFailure, EventFailed, Interrupted };

struct FallInfo {
  bool fell = false;
  double time = 0.0;       // [s]
  std::string reason;      // "base below 0.45 m", "l_shank touched the ground"
};

class SimLoop {
 public:
  /// @throws std::invalid_argument / ScenarioError when the scenario cannot be built.
  explicit SimLoop(const engine::Scenario& scenario);
  ~SimLoop();

  /// Advances one control period. Scenario events due at its start apply first.
  void tick();

  /// Schedules another push (interactive sessions). It is appended to scenario().pushes, so
  /// saving scenario() replays it. @pre push.start >= time() - dt / 2.
  /// @throws std::invalid_argument on an invalid push or a start in the past.
  void addPush(const engine::PushDef& push);
  /// Applies a parameter change prepared by controller().prepareParams(params), now, between
  /// two ticks, and records it in scenario().events at the current time.
  void applyControllerUpdate(const control::ParamValues& params,
                             const control::Controller::ParamUpdate& update);
  /// prepareParams and applyControllerUpdate in one call, on this thread.
  void setControllerParams(const control::ParamValues& params);
  /// The controller parameters in force now.
  const control::ParamValues& controllerParams() const { return params_; }

  /// A walking controller's walk changed between two ticks (control/walking/
  /// footstep_replan.hpp): the steps that have lifted off stay, the rest follows `gait`; a
  /// robot standing before or after its walk starts a new one shortly. The plan is checked
  /// for reach and the wall like the scenario's, prepared and applied at once, and the change
  /// is recorded in scenario().events (a saved session replays it).
  /// @throws std::invalid_argument (nothing changes) when the controller does not walk, the
  ///   gait is invalid, or its plan breaks a reach or wall limit or the walk so far.
  void setGait(const control::GaitDef& gait);
  /// Stops the walk: the steps that have lifted off and a closing step beside the last one
  /// (none if the feet stand squared up already), with the timing of the gait in force;
  /// before the first lift-off the walk is called off. Recorded like setGait.
  /// @throws std::invalid_argument (nothing changes) when the robot is not walking.
  void stopWalking();
  /// The gait in force: the scenario's, or the last one set; none without a gait section.
  const std::optional<control::GaitDef>& gait() const { return gait_; }

  /// The torque-loop and sensing parameters in force now, and their specs (whose defaults
  /// follow the current loop and sensing choices).
  const control::ParamValues& actuationParams() const { return actuation_params_; }
  std::vector<control::ParamSpec> actuationParamSpecs() const;
  /// Replaces the torque loop and the sensing model between two ticks, and records the change
  /// in scenario().events. The new loop starts in the steady state holding the torque applied
  /// last; the new filters start from the next sample. Cheap: call it on the physics thread.
  /// @throws std::invalid_argument (nothing changes) when the values are invalid.
  void setActuationParams(const control::ParamValues& params);
  /// Simulated time now [s].
  double time() const { return world_->time(); }
  /// True once the duration is reached, or continue_after has passed since a fall, or the
  /// state became non-finite.
  bool finished() const;
  RunStatus status() const;

  const engine::Scenario& scenario() const { return scenario_; }
  const control::Model& model() const { return *scenario_.model; }
  const engine::PhysicsWorld& world() const { return *world_; }
  const control::Controller& controller() const { return *controller_; }
  const TickRecord& record() const { return record_; }
  const FallInfo& fall() const { return fall_; }
  long ticks() const { return ticks_; }

  /// Impulse delivered so far by each push, world frame [N s].
  const std::vector<Eigen::Vector3d>& pushImpulses() const { return push_impulse_; }
  /// Largest horizontal distance of the CoM from its start so far [m].
  double maxComDeviation() const { return max_com_deviation_; }
  /// Horizontal distance of the CoM from its start now [m].
  double comDeviation() const;
  /// Largest horizontal slide of each sole while it touches the ground, from where it last
  /// touched down (its start for a standing foot), left and right [m].
  Eigen::Vector2d maxSoleSlide() const { return max_sole_slide_; }
  /// First time a robot body pressed on the wall; negative if never [s].
  double firstWallContact() const { return first_wall_contact_; }
  double maxWallForce() const { return max_wall_force_; }
  /// The measured ZMP of the last 1.5 s, oldest first, every 20 ms while it exists [m].
  std::vector<Eigen::Vector2d> zmpTrail() const;
  std::string numericalFailure() const { return numerical_failure_; }
  /// Why a scenario event could not be applied ("the event at t = 0.2 s: ..."); empty if none.
  const std::string& eventFailure() const { return event_failure_; }
  /// Which candidate contacts each hand reaches (refreshed every ContactReach::kPeriod);
  /// null without a wall, contact points or hands, or until enabled. A scenario that writes
  /// its log enables it from the start; a renderer calls enableContactReach().
  const ContactReachState* contactReach() const { return reach_ ? &reach_->state() : nullptr; }
  /// The scenario's faults and what they did; nullptr when it has none.
  const FaultInjector* faults() const { return faults_.get(); }
  void enableContactReach();
  /// The walk's figures so far (a scenario with a gait section); none otherwise.
  std::optional<WalkingFigures> walkingFigures() const;

 private:
  void sense();
  void applyDueEvents();
  void replaceActuation(const control::ParamValues& params);
  void replan(const control::GaitDef* gait);
  void resolvePush(const engine::PushDef& push);
  void applyPushes(double t0, double t1);
  void measure();
  void detectFall();

  engine::Scenario scenario_;
  std::unique_ptr<engine::PhysicsWorld> world_;
  std::unique_ptr<control::Controller> controller_;
  control::Sensors sensors_;
  control::Command command_;
  control::JointSensingState joint_sensing_;
  control::TorqueLoopState torque_loop_;
  control::Data data_;  // the model's scratch, for CoM and momentum of the true state
  std::unique_ptr<ContactReach> reach_;
  std::unique_ptr<FaultInjector> faults_;  // the scenario's faults; none without
  TickRecord record_;
  FallInfo fall_;
  long ticks_ = 0;
  std::vector<int> push_body_;             // per push
  std::vector<Eigen::Isometry3d> push_X_BF;  // per push: pushed frame in its body
  std::vector<Eigen::Vector3d> push_impulse_;
  Eigen::Vector3d p_WCom0_ = Eigen::Vector3d::Zero();
  double max_com_deviation_ = 0.0;
  int hand_body_[2] = {-2, -2};  // the bodies allowed on the wall (-2: no such hand)
  int left_sole_frame_ = -1;
  int right_sole_frame_ = -1;
  // each sole's position when it last touched down, and whether it touched last tick
  Eigen::Vector3d p_WSoleAnchor_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool sole_on_ground_[2] = {false, false};
  Eigen::Vector2d max_sole_slide_ = Eigen::Vector2d::Zero();
  double first_wall_contact_ = -1.0;
  double max_wall_force_ = 0.0;
  std::vector<Eigen::Vector2d> zmp_trail_;  // ring buffer of zmpTrail(), next write at zmp_trail_next_
  std::size_t zmp_trail_next_ = 0;
  std::string numerical_failure_;
  std::string event_failure_;
  control::ParamValues params_;   // controller parameters in force
  control::ParamValues actuation_params_;  // actuation parameters in force
  control::TorqueLoopDef loop_def_;        // built from them
  control::JointSensingDef sensing_def_;
  std::size_t next_event_ = 0;    // first scenario event not yet applied
  std::optional<control::GaitDef> gait_;  // in force (setGait, gait events)
  std::optional<WalkingMetrics> walking_metrics_;  // with a gait section
};

const char* toString(RunStatus status);

}  // namespace pushsim::app
