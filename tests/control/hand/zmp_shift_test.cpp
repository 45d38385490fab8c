#include "control/hand/zmp_shift.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

// the centre of pressure of the feet from the Newton-Euler equations 5.1-5.2 directly:
// total foot force F = m (cdd + g e_z) - f, moment about the origin
// M = c x m (cdd + g e_z) - p x f, and for forces on z = 0, M_x = y F_z, M_y = -x F_z
Eigen::Vector2d copFromNewtonEuler(const HandDef& def, const ComState& com,
                                   const Eigen::Vector3d& p, const Eigen::Vector3d& f) {
  const Eigen::Vector3d ma =
      def.mass * Eigen::Vector3d(com.a_WCom_xy.x(), com.a_WCom_xy.y(), def.gravity);
  const Eigen::Vector3d F = ma - f;
  const Eigen::Vector3d M = com.p_WCom.cross(ma) - p.cross(f);
  return Eigen::Vector2d(-M.y() / F.z(), M.x() / F.z());
}

TEST(ZmpShift, LipmZmpIsCMinusHeightTimesAccelOverG) {
  ComState com;
  com.p_WCom << 0.1, -0.2, 0.8;
  com.a_WCom_xy << 1.0, -0.5;
  const HandDef def;
  const Eigen::Vector2d z = zmpLipm(def, com);
  EXPECT_NEAR(z.x(), 0.1 - 0.8 * 1.0 / 9.81, 1e-15);
  EXPECT_NEAR(z.y(), -0.2 + 0.8 * 0.5 / 9.81, 1e-15);
  // with no hand force the feet's centre of pressure is the LIPM ZMP
  const Eigen::Vector2d cop =
      copFromNewtonEuler(def, com, Eigen::Vector3d(0, 0.5, 1), Eigen::Vector3d::Zero());
  EXPECT_NEAR((cop - z).norm(), 0.0, 1e-14);
}

TEST(ZmpShift, Eq59MatchesTheNewtonEulerCentreOfPressure) {
  std::mt19937_64 rng(1);
  const HandDef def;
  std::normal_distribution<double> N(0.0, 30.0);
  for (int trial = 0; trial < 200; ++trial) {
    const testing::RandomHandCase c = testing::randomHandCase(rng);
    const Eigen::Vector3d f(N(rng), N(rng), N(rng));
    const Eigen::Vector2d shift = zmpShift(def, c.com, c.contact.p_WC, f);
    const Eigen::Vector2d cop = copFromNewtonEuler(def, c.com, c.contact.p_WC, f);
    EXPECT_NEAR((zmpLipm(def, c.com) + shift - cop).norm(), 0.0, 1e-12);
  }
}

TEST(ZmpShift, EveryForceOnTheLineOfEq512ShiftsByDz) {
  std::mt19937_64 rng(2);
  const HandDef def;
  std::uniform_real_distribution<double> F(-300.0, 300.0);
  for (int trial = 0; trial < 200; ++trial) {
    const testing::RandomHandCase c = testing::randomHandCase(rng);
    const ForceLine line = forceLine(def, c.com, c.dZ, c.contact.p_WC);
    EXPECT_EQ(line.u_W.z(), 0.0);
    EXPECT_EQ(line.v_W.z(), 1.0);
    for (int k = 0; k < 5; ++k) {
      const double f_z = F(rng);
      const Eigen::Vector3d f = line.u_W + line.v_W * f_z;
      EXPECT_NEAR((zmpShift(def, c.com, c.contact.p_WC, f) - c.dZ).norm(), 0.0, 1e-14);
    }
  }
}

}  // namespace
}  // namespace pushsim::control
