// Seeded random pushes (engine/world/random_pushes): the same seed gives the same pushes, every
// draw stays inside its range, the intervals and the directions hold, bad defs name their field.
#include "engine/world/random_pushes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::engine {
namespace {

RandomPushesDef base() {
  RandomPushesDef d;
  d.seed = 42;
  d.force_min = 50.0;
  d.force_max = 150.0;
  d.duration_min = 0.1;
  d.duration_max = 0.3;
  d.interval_min = 0.5;
  d.interval_max = 1.5;
  d.start = 1.0;
  d.end = 200.0;
  d.links = {"chest", "pelvis"};
  return d;
}

TEST(RandomPushes, TheSameSeedGivesTheSamePushesAndAnotherSeedOthers) {
  const std::vector<PushDef> a = generateRandomPushes(base());
  const std::vector<PushDef> b = generateRandomPushes(base());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].force, b[i].force);
    EXPECT_EQ(a[i].direction_W, b[i].direction_W);
    EXPECT_EQ(a[i].link, b[i].link);
  }
  RandomPushesDef other = base();
  other.seed = 43;
  EXPECT_NE(generateRandomPushes(other)[0].start, a[0].start);
}

TEST(RandomPushes, EveryDrawStaysInItsRangeAndThePushesDoNotOverlap) {
  const RandomPushesDef d = base();
  const std::vector<PushDef> p = generateRandomPushes(d);
  // about 200 s / (0.2 + 1.0) s on average
  ASSERT_GT(p.size(), 120u);
  ASSERT_LT(p.size(), 220u);
  int chest = 0;
  double previous_end = d.start;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].name, "random" + std::to_string(i));
    EXPECT_GE(p[i].force, d.force_min);
    EXPECT_LE(p[i].force, d.force_max);
    EXPECT_GE(p[i].duration, d.duration_min);
    EXPECT_LE(p[i].duration, d.duration_max);
    const double gap = p[i].start - previous_end;
    EXPECT_GE(gap, d.interval_min - 1e-12);
    EXPECT_LE(gap, d.interval_max + 1e-12);
    EXPECT_LT(p[i].start, d.end);
    previous_end = p[i].start + p[i].duration;
    // the default direction: horizontal, unit
    EXPECT_NEAR(p[i].direction_W.norm(), 1.0, 1e-12);
    EXPECT_EQ(p[i].direction_W.z(), 0.0);
    chest += p[i].link == "chest";
    EXPECT_NO_THROW(validatePushDef(p[i]));
  }
  // both links are drawn
  EXPECT_GT(chest, 30);
  EXPECT_LT(chest, static_cast<int>(p.size()) - 30);
}

TEST(RandomPushes, DirectionsComeFromTheListOrTheCone) {
  RandomPushesDef d = base();
  d.directions = {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, -2.0, 0.0)};
  for (const PushDef& p : generateRandomPushes(d)) {
    EXPECT_TRUE(p.direction_W.isApprox(Eigen::Vector3d::UnitX()) || p.direction_W.isApprox(-Eigen::Vector3d::UnitY()))
        << p.direction_W.transpose();
  }
  d.directions.clear();
  d.cone_axis_W = Eigen::Vector3d(0.0, 1.0, 0.0);
  d.cone_half_angle = 0.5;  // [rad]
  double widest = 0.0;
  for (const PushDef& p : generateRandomPushes(d)) {
    const double angle = std::acos(std::clamp(p.direction_W.dot(Eigen::Vector3d::UnitY()), -1.0, 1.0));
    EXPECT_LE(angle, 0.5 + 1e-9);
    widest = std::max(widest, angle);
  }
  EXPECT_GT(widest, 0.4);  // it fills the cone
}

TEST(RandomPushes, TooManyPushesAndBadDefsAreErrorsNamingTheField) {
  RandomPushesDef d = base();
  d.interval_min = 0.0;
  d.interval_max = 1e-6;
  d.duration_min = d.duration_max = 1e-3;
  d.end = 1e6;
  try {
    generateRandomPushes(d);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than 10000 pushes"), std::string::npos) << e.what();
  }
  d = base();
  d.force_max = 10.0;  // below force_min
  try {
    validateRandomPushesDef(d);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("force_max"), std::string::npos) << e.what();
  }
  d = base();
  d.links.clear();
  EXPECT_THROW(validateRandomPushesDef(d), std::invalid_argument);
  d = base();
  d.directions = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(validateRandomPushesDef(d), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
