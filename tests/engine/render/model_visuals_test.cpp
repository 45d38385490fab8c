#include "engine/render/model_visuals.hpp"

#include <gtest/gtest.h>

#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/configuration.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::engine {
namespace {

// a base with a box visual and a link on a revolute joint with an offset cylinder visual
constexpr const char* kUrdf = R"(<robot name="two">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.2 0.3 0.4"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material></visual>
  </link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="10"/>
  </joint>
</robot>)";

TEST(ModelVisuals, VisualsArePosedAtTheirBodies) {
  const control::Model model = control::parseUrdfString(kUrdf);
  control::Data data(model);
  Eigen::VectorXd q = control::neutral(model);
  q.head<3>() = Eigen::Vector3d(1.0, 2.0, 0.5);
  q[7 + model.jointIndex("shoulder")] = M_PI / 2;  // the arm points along -y
  control::forwardKinematics(model, data, q);
  std::vector<SceneGeometry> out;
  appendModelVisuals(model, data.X_WB, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, GeometryKind::Box);
  EXPECT_LT((out[0].box_size - Eigen::Vector3d(0.2, 0.3, 0.4)).norm(), 1e-12);
  EXPECT_LT((out[0].X_WG.translation() - Eigen::Vector3d(1.0, 2.0, 0.5)).norm(), 1e-12);
  EXPECT_FLOAT_EQ(out[0].color.r, 1.0f);
  EXPECT_FLOAT_EQ(out[0].color.g, 0.0f);
  EXPECT_EQ(out[1].kind, GeometryKind::Cylinder);
  EXPECT_DOUBLE_EQ(out[1].radius, 0.05);
  EXPECT_DOUBLE_EQ(out[1].length, 0.5);
  // shoulder at base + 0.2 z, rotated +90 deg about x: the cylinder centre 0.25 along -y
  EXPECT_LT((out[1].X_WG.translation() - Eigen::Vector3d(1.0, 2.0 - 0.25, 0.7)).norm(), 1e-9);
  EXPECT_LT((out[1].X_WG.linear().col(2) - Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 1e-9);
}

TEST(ModelVisuals, WrongPoseCountIsAnError) {
  const control::Model model = control::parseUrdfString(kUrdf);
  std::vector<SceneGeometry> out;
  EXPECT_THROW(appendModelVisuals(model, {}, out), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
