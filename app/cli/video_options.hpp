#pragma once
// The --video/--frames/--fps/--size/--camera options shared by run and screenshot.
#include <CLI/CLI.hpp>
#include <string>

#include "engine/render/camera.hpp"

namespace pushsim::app {

struct VideoArgs {
  std::string video;
  std::string frames;
  double fps = 30.0;
  int width = 1280;
  int height = 720;
  std::string camera;  // empty: the scenario's camera
};

/// Adds the options to a subcommand; `with_outputs` adds --video and --frames.
void addVideoOptions(CLI::App& cmd, VideoArgs& args, bool with_outputs);

/// The scenario's camera, or the preset named by --camera (side, front, follow, free).
engine::CameraPresetDef chooseCamera(const VideoArgs& args, const engine::CameraPresetDef& scenario);

}  // namespace pushsim::app
