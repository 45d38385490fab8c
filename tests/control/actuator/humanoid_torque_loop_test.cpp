// The hydraulic torque loop of eq. 2.2 (the scenarios' `loop: eq2_2`) is stable on every
// joint of the shipped humanoid, each driving its own apparent inertia, sampled as the
// simulator runs it (physics at the control rate, the velocity held over a tick). With one
// plant sized for a 150 N m actuator on every joint, the 20 N m wrists' oil-column mode (the
// piston gain against a hand's inertia) was beyond what the 1 kHz coupling holds: the wrists
// chattered at up to 59 rad/s while the robot stood (docs/actuation.md).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "control/actuator/torque_loop_presets.hpp"
#include "control/actuator/torque_loop_response.hpp"
#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/urdf_parser.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::control {
namespace {

// 1 / (M^-1)_jj: the inertia joint j drives when every other joint and the base are free,
// the lowest it can see [kg m^2]
Eigen::VectorXd apparentJointInertia(const Model& model) {
  Data data(model);
  const Eigen::VectorXd q = neutral(model);
  Eigen::MatrixXd M = crba(model, data, q);
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
  const Eigen::MatrixXd M_inv = M.inverse();
  return M_inv.diagonal().tail(model.nj).cwiseInverse();
}

TEST(HumanoidTorqueLoop, EveryJointsLoopIsStableOnItsOwnInertia) {
  const Model model = parseUrdfFile(pushsim::testing::sourcePath("assets/humanoid/humanoid.urdf"));
  const Eigen::VectorXd inertia = apparentJointInertia(model);
  JointSensingDef sensing = idealJointSensingDef();
  sensing.rate = 1000.0;
  {
    const TorqueLoopDef loop = eq22TorqueLoopDef(model.effortLimits());
    for (int j = 0; j < model.nj; ++j) {
      JointLoad load;
      load.inertia = inertia[j];
      load.damping = 0.0;
      load.stiffness = 1.0;  // a weak spring: a free joint's position alone would sit at z = 1
      const double radius = spectralRadius(liftTorqueLoop(loop, j, sensing, load));
      EXPECT_LT(radius, 1.0) << model.joint_names[j] << " (J = " << inertia[j]
                             << " kg m^2, effort " << model.effortLimits()[j] << " N m)";
    }
  }
}

}  // namespace
}  // namespace pushsim::control
