#pragma once
// Test system of the LQR tests: a planar 2-link inverted pendulum whose foot is the floating
// base held flat by a contact, with its analytic mass matrix and potential Hessian.
#include <Eigen/Core>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::control::testing {

// A planar 2-link inverted pendulum on a foot: the foot is the floating base, held flat by a
// contact; the ankle and hip turn about y. Link i has mass m_i, its CoM c_i along its z axis,
// inertia Iyy_i about the CoM; the hip is l1 above the ankle.
constexpr double kM1 = 2.0, kC1 = 0.3, kI1 = 0.04, kL1 = 0.6;
constexpr double kM2 = 1.5, kC2 = 0.25, kI2 = 0.03;
constexpr double kG = 9.81;

inline std::string pendulumUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="pendulum_on_foot">
  <link name="foot">
    <inertial><origin xyz="0.02 0 0.01"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.3"/><mass value="2.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0.25"/><mass value="1.5"/>
      <inertia ixx="0.035" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.008"/></inertial>
  </link>
  <joint name="ankle" type="revolute">
    <parent link="foot"/><child link="link1"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="10" effort="100"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 0.6"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="10" effort="100"/>
  </joint>
</robot>)";
}

// M(theta) of the planar pendulum, and the Hessian H of its potential
// V = g (m1 c1 cos t1 + m2 (l1 cos t1 + c2 cos(t1 + t2))): M theta'' + dV/dtheta = tau, so
// about a held posture theta'' = -M^-1 H dtheta + M^-1 dtau.
inline Eigen::Matrix2d pendulumMass(double t2) {
  Eigen::Matrix2d M;
  const double c = std::cos(t2);
  M(0, 0) = kI1 + kI2 + kM1 * kC1 * kC1 + kM2 * (kL1 * kL1 + kC2 * kC2 + 2 * kL1 * kC2 * c);
  M(0, 1) = M(1, 0) = kI2 + kM2 * (kC2 * kC2 + kL1 * kC2 * c);
  M(1, 1) = kI2 + kM2 * kC2 * kC2;
  return M;
}

inline Eigen::Matrix2d pendulumPotentialHessian(double t1, double t2) {
  Eigen::Matrix2d H;
  const double c12 = std::cos(t1 + t2);
  H(0, 0) = -kG * ((kM1 * kC1 + kM2 * kL1) * std::cos(t1) + kM2 * kC2 * c12);
  H(0, 1) = H(1, 0) = -kG * kM2 * kC2 * c12;
  H(1, 1) = -kG * kM2 * kC2 * c12;
  return H;
}

struct PendulumCase {
  Model model;
  ContactSet contacts;
  Eigen::VectorXd q0;
  Eigen::VectorXd tau0;
};

inline PendulumCase pendulumCase(double t1, double t2) {
  PendulumCase c;
  c.model = parseUrdfString(pendulumUrdf(), "pendulum");
  c.contacts = makeContactSet(c.model, {{"foot", ContactType::Flat}});
  c.q0 = neutral(c.model);
  c.q0[7] = t1;
  c.q0[8] = t2;
  Data data(c.model);
  ContactData cdata(c.model, c.contacts);
  const GravityCompensationResult gc =
      gravityCompensation(c.model, data, c.contacts, cdata, c.q0, Eigen::VectorXd::Ones(1));
  EXPECT_TRUE(gc.feasible);
  c.tau0 = cdata.tau0;
  return c;
}

// x_j = T x picks the joint angles and rates out of the full state
inline Eigen::MatrixXd jointSelection(int nv) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(4, 2 * nv);
  T(0, 6) = T(1, 7) = T(2, nv + 6) = T(3, nv + 7) = 1.0;
  return T;
}

}  // namespace pushsim::control::testing
