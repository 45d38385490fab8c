#pragma once
// Seeded random pushes (a scenario's `random_pushes:` section): the robustness test that
// learning frameworks ship as a push callback, as plain pushes of the scenario, so that a run,
// a sweep (the success rate over a force range) and a long soak use the same thing, and a run
// replays them exactly from its seed. Generated once at load; each one is an ordinary
// constant-force PushDef listed in summary.json.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/world/push.hpp"

namespace pushsim::engine {

struct RandomPushesDef {
  std::uint64_t seed = 1;
  double force_min = 0.0, force_max = 0.0;        // [N], 0 <= min <= max
  double duration_min = 0.1, duration_max = 0.1;  // [s], 0 < min <= max
  // from the end of one push to the start of the next (the first: from `start`) [s],
  // 0 <= min <= max, max > 0
  double interval_min = 1.0, interval_max = 2.0;
  double start = 0.0;  // [s], >= 0
  double end = std::numeric_limits<double>::infinity();  // no push starts at or after it [s]
  // the direction: one of `directions` (unit), else uniform in the cone of half angle
  // cone_half_angle [rad] about cone_axis_W; with neither, horizontal and uniform in azimuth
  std::vector<Eigen::Vector3d> directions;
  Eigen::Vector3d cone_axis_W = Eigen::Vector3d::Zero();  // zero: no cone
  double cone_half_angle = 0.0;
  std::vector<std::string> links;  // drawn uniformly, at least one
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // the application point in the link [m]
  std::size_t max_pushes = 10000;
};

/// @throws std::invalid_argument naming the field ("RandomPushesDef.force_max: ...").
void validateRandomPushesDef(const RandomPushesDef& def);

/// The pushes, named random0, random1, ... in time order. The same def gives the same pushes
/// on every machine: the draws come from SplitMix64 on the seed, not from <random>'s
/// distributions, whose results the C++ standard leaves to each library.
/// @throws std::invalid_argument when the def is invalid or gives more than max_pushes.
std::vector<PushDef> generateRandomPushes(const RandomPushesDef& def);

}  // namespace pushsim::engine
