#include "app/gui/param_panel.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pushsim::app
