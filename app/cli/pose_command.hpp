#pragma once
// `pushsim pose URDF --name NAME (--height M | --knee RAD)`: a standing posture for a robot
// (both soles flat and level on the ground, the CoM over their midpoint;
// engine/scenario/standing_pose.hpp), written as a named posture into the robot's postures
// file (robot.yaml's, or --postures) atomically; the other postures stay as they were, and an
// existing name is replaced only with --force.
#include <CLI/CLI.hpp>

namespace pushsim::app {

void registerPoseCommand(CLI::App& app);

}  // namespace pushsim::app
