#include "app/gui/param_panel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/controller/posture_pd.hpp"

namespace pushsim::app {
namespace {

TEST(ParamPanel, DragSpeedFollowsTheValue) {
  EXPECT_FLOAT_EQ(dragSpeed(300.0, 0.0, 1e5), 3.0f);
  EXPECT_FLOAT_EQ(dragSpeed(-2.0, -10.0, 10.0), 0.02f);
  EXPECT_FLOAT_EQ(dragSpeed(0.0, 0.0, 0.5), 0.005f);
  EXPECT_GT(dragSpeed(0.0, 0.0, 1e300), 0.0f);
}

// a scripted value outside the spec is refused with the range, and nothing changes (it was
// clamped silently: `param R -5` ran with 1e-9)
TEST(ParamPanel, SetEverywhereRefusesValuesOutsideTheSpec) {
  const std::vector<control::ParamSpec> specs = control::PosturePd::paramSpecs();
  control::ParamValues v = control::defaultParams(specs, 5);
  setParamEverywhere(specs, v, "kd", 12.5);
  EXPECT_EQ(v.at("kd"), Eigen::VectorXd::Constant(5, 12.5));
  const control::ParamSpec* kd = control::findParam(specs, "kd");
  setParamEverywhere(specs, v, "kd", kd->max);
  EXPECT_EQ(v.at("kd"), Eigen::VectorXd::Constant(5, kd->max));
  for (const double bad : {kd->max * 10.0, kd->min - 1.0, std::nan("")}) {
    try {
      setParamEverywhere(specs, v, "kd", bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("parameter 'kd' must be in ["), std::string::npos) << e.what();
    }
    EXPECT_EQ(v.at("kd"), Eigen::VectorXd::Constant(5, kd->max));
  }
  EXPECT_THROW(setParamEverywhere(specs, v, "nope", 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::app
