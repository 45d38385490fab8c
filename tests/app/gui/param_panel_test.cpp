#include "app/gui/param_panel.hpp"

#include <gtest/gtest.h>

#include "control/actuator/actuation_params.hpp"
#include "control/controller/posture_pd.hpp"

namespace pushsim::app {
namespace {

TEST(ParamPanel, DragSpeedFollowsTheValue) {
  EXPECT_FLOAT_EQ(dragSpeed(300.0, 0.0, 1e5), 3.0f);
  EXPECT_FLOAT_EQ(dragSpeed(-2.0, -10.0, 10.0), 0.02f);
  EXPECT_FLOAT_EQ(dragSpeed(0.0, 0.0, 0.5), 0.005f);
  EXPECT_GT(dragSpeed(0.0, 0.0, 1e300), 0.0f);
}

TEST(ParamPanel, SetEverywhereClampsToTheSpec) {
  const std::vector<control::ParamSpec> specs = control::PosturePd::paramSpecs();
  control::ParamValues v = control::defaultParams(specs, 5);
  setParamEverywhere(specs, v, "kd", 12.5);
  EXPECT_EQ(v.at("kd"), Eigen::VectorXd::Constant(5, 12.5));
  const control::ParamSpec* kd = control::findParam(specs, "kd");
  setParamEverywhere(specs, v, "kd", kd->max * 10.0);
  EXPECT_EQ(v.at("kd"), Eigen::VectorXd::Constant(5, kd->max));
  EXPECT_THROW(setParamEverywhere(specs, v, "nope", 1.0), std::invalid_argument);
}

TEST(ParamPanel, ChangingTheLoopTakesItsDefaultsUnlessTuned) {
  using control::LoopChoice;
  using control::SensingChoice;
  const control::ParamValues ideal = control::defaultParams(
      control::actuationParamSpecs(LoopChoice::Ideal, SensingChoice::Ideal), 3);
  const control::ParamValues eq21 = control::defaultParams(
      control::actuationParamSpecs(LoopChoice::Eq21, SensingChoice::Ideal), 3);
  control::ParamValues before = ideal;
  before["piston_gain"][0] = 20.0;  // tuned by the user before
  control::ParamValues after = before;
  after["loop"][0] = static_cast<double>(LoopChoice::Eq21);
  adoptChoiceDefaults(before, after, 3);
  EXPECT_EQ(after.at("inner_rate"), eq21.at("inner_rate"));
  EXPECT_EQ(after.at("delay_steps"), eq21.at("delay_steps"));
  EXPECT_EQ(after.at("k_vc"), eq21.at("k_vc"));
  EXPECT_DOUBLE_EQ(after.at("piston_gain")[0], 20.0);
  EXPECT_NO_THROW(control::validateParams(
      control::actuationParamSpecs(LoopChoice::Eq21, SensingChoice::Ideal), after, 3));
}

}  // namespace
}  // namespace pushsim::app
