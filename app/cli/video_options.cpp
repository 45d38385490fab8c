#include "app/cli/video_options.hpp"

namespace pushsim::app {

void addVideoOptions(CLI::App& cmd, VideoArgs& args, bool with_outputs) {
  if (with_outputs) {
    cmd.add_option("--video", args.video, "write an H.264 MP4 of the run (through ffmpeg)");
    cmd.add_option("--frames", args.frames, "write the frames as PNGs into this folder");
    cmd.add_option("--fps", args.fps, "video frames per second")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  }
  cmd.add_option("--width", args.width, "image width [px]")->check(CLI::Range(16, 7680))->capture_default_str();
  cmd.add_option("--height", args.height, "image height [px]")->check(CLI::Range(16, 4320))->capture_default_str();
  cmd.add_option("--camera", args.camera, "camera preset instead of the scenario's")
      ->check(CLI::IsMember({"side", "front", "follow", "free"}));
}

engine::CameraPresetDef chooseCamera(const VideoArgs& args, const engine::CameraPresetDef& scenario) {
  engine::CameraPresetDef def = scenario;
  if (args.camera == "side") def.preset = engine::CameraPreset::Side;
  if (args.camera == "front") def.preset = engine::CameraPreset::Front;
  if (args.camera == "follow") def.preset = engine::CameraPreset::FollowCom;
  if (args.camera == "free") def.preset = engine::CameraPreset::Free;
  return def;
}

}  // namespace pushsim::app
