#include "app/cli/pose_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "engine/scenario/posture_writer.hpp"
#include "engine/scenario/standing_pose.hpp"

namespace pushsim::app {
namespace {

struct PoseArgs {
  engine::StandingPoseRequest request;
  double height = 0.0;
  double knee = 0.0;
  double width = 0.0;
  bool force = false;
};

void runPoseCommand(const PoseArgs& args, const CLI::App& cmd) {
  engine::StandingPoseRequest request = args.request;
  if (cmd.count("--height") > 0) request.com_height = args.height;
  if (cmd.count("--knee") > 0) request.knee_bend = args.knee;
  if (cmd.count("--width") > 0) request.width = args.width;
  const engine::StandingPose pose = engine::computeStandingPose(request);
  engine::writePosture(pose.postures, pose.posture, pose.model, pose.comments, args.force);
  std::printf("pose: wrote posture '%s' into %s (%d Gauss-Newton steps, residual %.3g)\n",
              pose.posture.name.c_str(), pose.postures.c_str(), pose.solve.iterations, pose.solve.residual);
  for (const std::string& line : pose.comments) std::printf("  %s\n", line.c_str());
  std::printf("  base position [m]: [%.6f, %.6f, %.6f]\n", pose.posture.q[0], pose.posture.q[1], pose.posture.q[2]);
  for (const int k : pose.solve.knees) {
    std::printf("  knee %s: %.6f rad\n", pose.model.joint_names[static_cast<std::size_t>(k)].c_str(),
                pose.posture.q[7 + k]);
  }
}

}  // namespace

void registerPoseCommand(CLI::App& app) {
  auto args = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pose", "compute a standing posture (soles flat on the ground, CoM over their midpoint) and write it "
              "as a named posture into the robot's postures file");
  cmd->add_option("urdf", args->request.urdf, "the robot's URDF (its robot.yaml is read from beside it)")->required();
  cmd->add_option("--name", args->request.name, "name of the posture written")->required();
  cmd->add_option("--height", args->height, "CoM height above the ground [m]");
  cmd->add_option("--knee", args->knee, "knee bend: the knee joints' angle [rad], the CoM height follows");
  cmd->add_option("--width", args->width, "distance between the sole centres [m] (default: the seed's)");
  cmd->add_option("--from", args->request.from,
                  "seed posture of the postures file: its base orientation and the joints off the legs are "
                  "kept (default: stand if the file has it, else every joint at 0 rad)");
  cmd->add_option("--postures", args->request.postures,
                  "postures file written (default: robot.yaml's, else postures.yaml beside the URDF)");
  cmd->add_flag("--force", args->force, "replace a posture of the same name");
  cmd->callback([args, cmd] { runPoseCommand(*args, *cmd); });
}

}  // namespace pushsim::app
