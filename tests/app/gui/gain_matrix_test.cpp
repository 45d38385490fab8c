// The GUI's gain heatmap reads Controller::gainsInUse for every controller type, so each one
// shows the matrix it uses, named by its design.
#include "app/gui/gain_matrix.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "app/runner/sim_loop.hpp"
#include "control/controller/controller_registry.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::sourcePath;

TEST(GainMatrix, EveryControllerShowsTheGainsItUses) {
  const engine::Scenario stand = engine::loadScenario(sourcePath("scenarios/lqr_stand.yaml"));
  const engine::Scenario walk = engine::loadScenario(sourcePath("scenarios/walk_in_place.yaml"));
  const std::map<std::string, std::string> label = {{"pd_posture", "joint PD"},
                                                    {"pd_diag", "PD diagonal"},
                                                    {"lqr", "double support"},
                                                    {"lqr_momentum", "double support"},
                                                    {"walking_lqr", ""}};
  for (const control::ControllerType& type : control::controllerTypes()) {
    SCOPED_TRACE(type.name);
    ASSERT_EQ(label.count(type.name), 1u) << "a controller type this test does not know";
    engine::Scenario s = type.name == "walking_lqr" ? walk : stand;
    s.controller.type = type.name;
    s.controller.params = control::defaultParams(type.params(), s.model->nj);
    SimLoop loop(s);
    loop.tick();  // the walking controller picks its gain set in its first tick
    const control::GainsInUse in_use = loop.controller().gainsInUse();
    ASSERT_NE(in_use.K, nullptr);
    const std::shared_ptr<const GainMatrix> g = controllerGains(loop.controller(), loop.model(), jointLimbs(s));
    ASSERT_TRUE(g);
    EXPECT_EQ(g->K, *in_use.K);
    EXPECT_EQ(g->K.rows(), loop.model().nj);
    EXPECT_EQ(g->K.cols(), 2 * loop.model().nv);
    EXPECT_EQ(g->rows.size(), static_cast<std::size_t>(loop.model().nj));
    EXPECT_EQ(g->cols.size(), static_cast<std::size_t>(2 * loop.model().nv));
    EXPECT_EQ(g->title.rfind("K of " + type.name, 0), 0u) << g->title;
    EXPECT_NE(g->title.find(std::string(in_use.label)), std::string::npos) << g->title;
    if (!label.at(type.name).empty()) {
      EXPECT_NE(g->title.find(label.at(type.name)), std::string::npos) << g->title;
    }
    EXPECT_EQ(gainsIdentity(loop.controller()), in_use.K);
    // a joint PD has its gains on the joints' own columns alone
    if (type.name == "pd_posture" || type.name == "pd_diag") {
      const int nv = loop.model().nv;
      EXPECT_EQ(g->K.leftCols(6).norm(), 0.0);
      EXPECT_EQ(g->K.middleCols(nv, 6).norm(), 0.0);
      EXPECT_NEAR(g->K.cwiseAbs().sum(), g->K.diagonal(6).cwiseAbs().sum() + g->K.diagonal(nv + 6).cwiseAbs().sum(),
                  1e-9);
    }
  }
}

// rows group by the robot description's joint groups and the chains' sides, not by joint
// names: our humanoid's limbs as before, JVRC-1's upper-case joints the same way
TEST(GainMatrix, RowsGroupByTheRobotDescriptionsJointGroups) {
  const engine::Scenario ours = engine::loadScenario(sourcePath("scenarios/lqr_stand.yaml"));
  const std::vector<std::string> limbs = jointLimbs(ours);
  ASSERT_EQ(limbs.size(), 31u);
  EXPECT_EQ(limbs[0], "left legs");    // l_hip_fe
  EXPECT_EQ(limbs[7], "right legs");   // r_hip_fe
  EXPECT_EQ(limbs[14], "torso");       // torso_fe: on both arms' chains, so no side
  EXPECT_EQ(limbs[17], "left arms");   // l_shoulder_fe
  EXPECT_EQ(limbs[30], "right arms");  // r_wrist_aa
  GainMatrix g;
  labelGains(*ours.model, limbs, g);
  EXPECT_EQ(g.row_breaks, (std::vector<int>{0, 7, 14, 17, 24}));

  const engine::Scenario jvrc1 = engine::loadScenario(sourcePath("scenarios/jvrc1_stand.yaml"));
  SimLoop loop(jvrc1);
  const std::shared_ptr<const GainMatrix> k = controllerGains(loop.controller(), loop.model(), jointLimbs(jvrc1));
  ASSERT_TRUE(k);
  // R leg, L leg, WAIST (torso), NECK (head, on no chain), R arm, L arm
  EXPECT_EQ(k->row_breaks, (std::vector<int>{0, 6, 12, 15, 18, 25}));
  EXPECT_EQ(jointLimbs(jvrc1)[15], "head");
  EXPECT_EQ(jointLimbs(jvrc1)[25], "left arms");
}

}  // namespace
}  // namespace pushsim::app
