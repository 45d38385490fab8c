#pragma once
// Renders a SimLoop to video frames headless: an EGL context, the GL renderer, a frame
// clock decoupled from the physics rate, and the PNG and MP4 sinks. Each frame's conversion
// and sink writes run on a FramePipeline worker while the next frame renders.
#include <filesystem>
#include <memory>
#include <optional>

#include "app/runner/scene_builder.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/egl_context.hpp"
#include "engine/render/frame_clock.hpp"
#include "engine/render/frame_pipeline.hpp"
#include "engine/render/frame_sink.hpp"
#include "engine/render/gl_renderer.hpp"

namespace pushsim::app {

struct VideoOptions {
  std::filesystem::path video;       // MP4 file; empty for none
  std::filesystem::path frames_dir;  // PNG sequence folder; empty for none
  double fps = 30.0;                 // [1/s]
  int width = 1280;                  // [px]
  int height = 720;                  // [px]
  engine::CameraPresetDef camera;    // usually the scenario's
  SceneOverlays overlays;
};

class FrameRecorder {
 public:
  /// Opens the context and the sinks and writes the frame of time 0.
  /// @throws std::runtime_error when no EGL context can be made, ffmpeg is missing or a
  ///   mesh cannot be read; std::invalid_argument on bad sizes or fps.
  FrameRecorder(const SimLoop& loop, const VideoOptions& options);
  ~FrameRecorder();

  /// Writes the frames due at the loop's current tick.
  void onTick(const SimLoop& loop);
  /// Waits for the frames in flight and completes every output (renames them into place).
  /// @throws what a sink threw while writing a frame.
  void finish();
  std::int64_t framesWritten() const { return frames_; }

 private:
  void renderFrames(const SimLoop& loop, int count);

  VideoOptions options_;
  engine::EglContext context_;
  engine::GlRenderer renderer_;
  engine::FrameClock clock_;
  std::vector<std::unique_ptr<engine::FrameSink>> sinks_;
  engine::Scene scene_;
  engine::RawFrame raw_;
  std::int64_t frames_ = 0;
  engine::FramePipeline pipeline_;  // after sinks_: its worker writes to them, so it stops first
};

/// Renders one image of the loop's current state.
/// @throws as FrameRecorder.
engine::ImageRgb8 renderSnapshot(const SimLoop& loop, const engine::CameraPresetDef& camera,
                                 int width, int height, const SceneOverlays& overlays = {});

}  // namespace pushsim::app
