#pragma once
// The torque loop and the joint sensing as ParamSpecs, so that scenarios set them and the
// GUI tunes them live through the same mechanism as the controllers' parameters.
//
// The loop's gains follow the design rule of torque_loop_presets.hpp from the chosen loop,
// the plant and the crossover; k_vc and the bias can be set apart from it. Defaults depend on
// the chosen `loop` and `sensing`, so the spec list is made for a choice of both.
#include <cstdint>
#include <vector>

#include "control/actuator/joint_sensing.hpp"
#include "control/actuator/torque_loop.hpp"
#include "control/controller/param_spec.hpp"

namespace pushsim::control {

enum class LoopChoice { Ideal = 0, Eq21 = 1, Eq22 = 2 };
enum class SensingChoice { Ideal = 0, Robot = 1 };

/// Every actuation parameter, with the defaults of this choice of loop and sensing.
std::vector<ParamSpec> actuationParamSpecs(LoopChoice loop, SensingChoice sensing);

/// The choices stored in a complete set of actuation values.
LoopChoice loopChoice(const ParamValues& values);
SensingChoice sensingChoice(const ParamValues& values);

/// After a loop or sensing choice changed from `before` to `after` (actuation values): the
/// entries left at the old choice's defaults take the new choice's defaults; entries set
/// otherwise stay. The GUI's panel and a scenario event that changes a choice both use it.
void adoptChoiceDefaults(const ParamValues& before, ParamValues& after, int nj);

/// The torque loop of `values` for joints with these effort limits [N m].
/// @throws std::invalid_argument naming the parameter when the result is invalid.
TorqueLoopDef torqueLoopFromParams(const ParamValues& values, const Eigen::VectorXd& effort);

/// The sensing of `values`, sampled at `rate` [Hz] with noise seed `seed`.
/// @throws std::invalid_argument naming the parameter when the result is invalid.
JointSensingDef jointSensingFromParams(const ParamValues& values, double rate, std::uint64_t seed);

}  // namespace pushsim::control
