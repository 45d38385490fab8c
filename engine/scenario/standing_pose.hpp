#pragma once
// `pushsim pose` without the command line: a robot's model as a scenario loads it (its
// robot.yaml applied), a seed posture, control::standingPosture, and the named posture that
// results, ready for writePosture (posture_writer.hpp). The tests drive this directly.
#include <optional>
#include <string>
#include <vector>

#include "control/model/model.hpp"
#include "control/model/standing_posture.hpp"
#include "engine/scenario/posture_file.hpp"

namespace pushsim::engine {

struct StandingPoseRequest {
  std::string urdf;            // the robot's URDF; its robot.yaml is read from beside it
  std::string postures;        // the postures file; empty: the description's
  std::string name;            // of the posture written
  std::optional<double> com_height;  // [m]; exactly one of the two
  std::optional<double> knee_bend;   // [rad]
  std::optional<double> width;       // between the sole centres [m]; default: the seed's
  std::string from;            // seed posture in the postures file; empty: "stand" when the
                               // file has it, else every joint at 0 rad
};

struct StandingPose {
  control::Model model;        // the model the posture is for (locked joints, sole frames)
  std::string postures;        // the postures file it goes into (absolute)
  std::string seed;            // the seed's name, or "zero" for the zero configuration
  double width = 0.0;          // [m]
  Posture posture;             // double support
  control::StandingPostureResult solve;
  std::vector<std::string> comments;  // what the posture is, for its block in the file
};

/// @throws ScenarioError naming the file or the option (urdf, postures, --from, ...) when the
///   input is bad, or when the solve does not converge or leaves a joint outside its limits;
///   control::UrdfError for the URDF.
StandingPose computeStandingPose(const StandingPoseRequest& request);

}  // namespace pushsim::engine
