#pragma once
// Applies a scenario's faults (engine/world/fault.hpp) inside SimLoop's tick, where hardware
// would meet them: the sensor faults on what the controller reads (after the sensing model), the
// actuator faults on the torque that reaches the joints (after the torque loop), ice and
// payloads on the physics, switched on and off at their windows' edges. The controller is not
// told; the log and the summary are.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "control/controller/controller.hpp"
#include "control/model/model.hpp"
#include "engine/world/fault.hpp"
#include "engine/world/physics_world.hpp"

namespace pushsim::app {

class FaultInjector {
 public:
  /// @throws std::invalid_argument naming the fault when its joint, foot or link is not the
  ///   model's (the loader checks first; this is for faults built in code).
  FaultInjector(const control::Model& model, std::vector<engine::FaultDef> faults, int left_foot_body,
                int right_foot_body);

  /// The sensor faults active at t [s] on the controller's readings (joints in q.tail(nj),
  /// v.tail(nj); the feet's force and CoP). Sets the active flags.
  void corruptSensors(double t, control::Sensors& s);
  /// The actuator faults active at t on the torques reaching the joints [N m].
  void corruptTorques(double t, Eigen::VectorXd& tau);
  /// Ice and payloads: switched on the world at the start of their windows and off at the end.
  void applyToWorld(double t, engine::PhysicsWorld& world);

  const std::vector<engine::FaultDef>& faults() const { return faults_; }
  /// Per fault: active in the tick last corrupted (1) or not (0).
  const std::vector<double>& active() const { return active_; }
  /// Per fault: the first and last times it was active [s]; NaN if it never was.
  const std::vector<double>& firstActive() const { return first_; }
  const std::vector<double>& lastActive() const { return last_; }

 private:
  struct Bound {
    int joint = -1;  // index into the nj actuated joints
    int body = -1;   // payload's body, or the foot's
    bool applied = false;  // payload: in force now
    double held_q = 0.0;   // sensor_stuck: the reading at the onset
    bool holding = false;
    std::uint64_t rng = 0;  // sensor_noise
  };
  double gaussian(std::uint64_t& state);
  void mark(std::size_t i, double t);

  int nq_ = 0, nv_ = 0, nj_ = 0;
  std::vector<engine::FaultDef> faults_;
  std::vector<Bound> bound_;
  std::vector<double> active_, first_, last_;
  double friction_[2] = {1.0, 1.0};  // the factor in force under each foot
};

}  // namespace pushsim::app
