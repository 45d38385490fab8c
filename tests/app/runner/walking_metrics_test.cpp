// WalkingMetrics on a scripted telemetry stream: RMSEs against closed forms, the torque
// jumps sorted into "at a contact change" and "elsewhere" by their distance in time.
#include "app/runner/walking_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/walking/footstep_plan.hpp"
#include "control/walking/walking_plan_view.hpp"

namespace pushsim::app {
namespace {

// publishes whatever the test writes into its telemetry
class ScriptedWalker final : public control::Controller {
 public:
  ScriptedWalker() {
    for (const char* n : {"support", "zmp_ref_x", "zmp_ref_y", "com_ref_x", "com_ref_y", "ik_residual",
                          "ff_status", "steps_landed", "max_landing_error", "early_touchdowns",
                          "late_touchdowns", "missing_touchdowns", "unexpected_liftoffs", "plan_delay"}) {
      tm.add(n);
    }
  }
  std::string_view type() const override { return "scripted"; }
  ParamUpdate prepareParams(const control::ParamValues&) const override { return {}; }
  void step(const control::Sensors&, control::Command&) override {}
  const control::Telemetry& telemetry() const override { return tm; }
  const control::WalkingPlanView* walkingPlan() const override { return &view; }
  void set(const char* name, double value) {
    for (std::size_t i = 0; i < tm.names.size(); ++i) {
      if (tm.names[i] == name) tm.values[static_cast<Eigen::Index>(i)] = value;
    }
  }
  control::Telemetry tm;
  control::WalkingPlanView view;
};

// a plan of `steps` steps in place, its view walking; `landed_before`: touchdowns before it
// began (a new walk counts from 0 again)
void walkingView(ScriptedWalker& w, int steps, bool walking, int landed_before = 0) {
  auto plan = std::make_shared<control::FootstepPlan>();
  plan->steps.resize(static_cast<std::size_t>(steps));
  w.view.plan = plan;
  w.view.walking = walking;
  w.view.steps_planned = landed_before + steps;
}

TEST(WalkingMetrics, RmseOfConstantOffsetsAndNoContactTicksLeftOut) {
  ScriptedWalker w;
  walkingView(w, 4, false);
  WalkingMetrics m(w, 1, 1e-3);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(1);
  // standing before the walk: not counted
  m.add(0.0, tau, Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.8));
  w.view.walking = true;
  for (int k = 1; k <= 100; ++k) {
    const double t = k * 1e-3;
    // the ZMP 3 mm off in x and 4 mm in y; every other tick no ground contact (NaN)
    const Eigen::Vector3d zmp = k % 2 ? Eigen::Vector3d(0.003, 0.004, 0.0) : Eigen::Vector3d::Constant(NAN);
    m.add(t, tau, zmp, Eigen::Vector3d(0.0, (k % 2 ? 0.001 : -0.001), 0.8));
  }
  const WalkingFigures f = m.figures();
  EXPECT_EQ(f.samples, 100);
  EXPECT_NEAR(f.zmp_rmse.x(), 0.003, 1e-15);
  EXPECT_NEAR(f.zmp_rmse.y(), 0.004, 1e-15);
  EXPECT_NEAR(f.zmp_rmse_norm, 0.005, 1e-15);
  EXPECT_NEAR(f.com_rmse.y(), 0.001, 1e-15);
  EXPECT_EQ(f.com_rmse.x(), 0.0);
  EXPECT_EQ(f.steps_planned, 4);
  // a replan that adds steps is what is planned now
  walkingView(w, 6, true);
  m.add(0.2, tau, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_EQ(m.figures().steps_planned, 6);
  // a new walk (a recovery walk from standing) after 6 landed adds its own steps
  walkingView(w, 2, true, 6);
  m.add(0.3, tau, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_EQ(m.figures().steps_planned, 8);
}

TEST(WalkingMetrics, JumpsNearASwitchCountAtTheSwitchBeforeOrAfterIt) {
  ScriptedWalker w;
  walkingView(w, 1, true);
  const double dt = 1e-3;
  WalkingMetrics m(w, 2, dt, 0.03);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(2);
  const Eigen::Vector3d zmp = Eigen::Vector3d::Zero(), com = Eigen::Vector3d::Zero();
  // tick k at t = k dt: a 5 N m jump at k = 100 (far from any switch), a 20 N m jump at
  // k = 480 (20 ms before the switch at k = 500), a 7 N m jump at k = 520 (20 ms after) and
  // a 9 N m jump at k = 560 (60 ms after)
  for (int k = 1; k <= 700; ++k) {
    if (k == 100) tau[0] += 5.0;
    if (k == 480) tau[1] -= 20.0;
    if (k == 520) tau[0] += 7.0;
    if (k == 560) tau[1] += 9.0;
    if (k == 500) w.set("support", 1.0);
    m.add(k * dt, tau, zmp, com);
  }
  WalkingFigures f = m.figures();
  EXPECT_EQ(f.contact_changes, 1);
  EXPECT_DOUBLE_EQ(f.max_torque_jump_at_switch, 20.0);
  EXPECT_DOUBLE_EQ(f.max_torque_jump_elsewhere, 9.0);
}

TEST(WalkingMetrics, RejectsAControllerWithoutWalkingTelemetry) {
  class Standing final : public control::Controller {
   public:
    std::string_view type() const override { return "standing"; }
    ParamUpdate prepareParams(const control::ParamValues&) const override { return {}; }
    void step(const control::Sensors&, control::Command&) override {}
    const control::Telemetry& telemetry() const override { return tm; }
    control::Telemetry tm;
  } standing;
  EXPECT_THROW(WalkingMetrics(standing, 1, 1e-3), std::invalid_argument);
  ScriptedWalker no_view;  // the signals without the plan view are not enough either
  class Blind final : public control::Controller {
   public:
    explicit Blind(const control::Telemetry& t) : tm(t) {}
    std::string_view type() const override { return "blind"; }
    ParamUpdate prepareParams(const control::ParamValues&) const override { return {}; }
    void step(const control::Sensors&, control::Command&) override {}
    const control::Telemetry& telemetry() const override { return tm; }
    control::Telemetry tm;
  } blind(no_view.tm);
  EXPECT_THROW(WalkingMetrics(blind, 1, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
