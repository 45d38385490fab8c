#include "control/actuator/actuation_params.hpp"

#include <gtest/gtest.h>

namespace pushsim::control {
namespace {

TEST(ActuationParams, ChangingTheLoopTakesItsDefaultsUnlessTuned) {
  const ParamValues ideal = defaultParams(
      actuationParamSpecs(LoopChoice::Ideal, SensingChoice::Ideal), 3);
  const ParamValues eq21 = defaultParams(
      actuationParamSpecs(LoopChoice::Eq21, SensingChoice::Ideal), 3);
  ParamValues before = ideal;
  before["piston_gain"][0] = 20.0;  // tuned by the user before
  ParamValues after = before;
  after["loop"][0] = static_cast<double>(LoopChoice::Eq21);
  adoptChoiceDefaults(before, after, 3);
  EXPECT_EQ(after.at("inner_rate"), eq21.at("inner_rate"));
  EXPECT_EQ(after.at("delay_steps"), eq21.at("delay_steps"));
  EXPECT_EQ(after.at("k_vc"), eq21.at("k_vc"));
  EXPECT_DOUBLE_EQ(after.at("piston_gain")[0], 20.0);
  EXPECT_NO_THROW(validateParams(
      actuationParamSpecs(LoopChoice::Eq21, SensingChoice::Ideal), after, 3));
}

}  // namespace
}  // namespace pushsim::control
