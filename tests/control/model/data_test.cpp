#include "control/model/data.hpp"

#include <gtest/gtest.h>

#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class DataTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    tree_ = testing::loadCase(GetParam());
  }
  testing::TreeCase tree_;
};

TEST_P(DataTest, DofTreeMatchesTheBodyTree) {
  const Model& model = tree_.model;
  const Data data(model);
  ASSERT_EQ(static_cast<int>(data.dof_parent.size()), model.nv);
  EXPECT_EQ(data.dof_parent[0], -1);
  for (int k = 1; k < model.nv; ++k) {
    EXPECT_LT(data.dof_parent[k], k);
    EXPECT_GE(data.dof_parent[k], 0);
    EXPECT_EQ(data.dof_depth[k], data.dof_depth[data.dof_parent[k]] + 1);
  }
  for (int b = 1; b < data.nb; ++b) {
    const int k = data.body_last_dof[b];
    EXPECT_EQ(data.dof_body[k], b);
    // the parent dof is the last dof of the parent body
    EXPECT_EQ(data.dof_parent[k], data.body_last_dof[model.bodies[b].parent]);
  }
  EXPECT_EQ(data.body_last_dof[0], 5);
  EXPECT_EQ(data.M.rows(), model.nv);
  EXPECT_EQ(static_cast<int>(data.X_WF.size()), static_cast<int>(model.frames.size()));
}

TEST_P(DataTest, InconsistentModelThrows) {
  Model broken = tree_.model;
  broken.nv += 1;
  EXPECT_THROW(Data{broken}, std::invalid_argument);
  Model reordered = tree_.model;
  reordered.bodies.back().parent = static_cast<int>(reordered.bodies.size()) - 1;
  EXPECT_THROW(Data{reordered}, std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Trees, DataTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
