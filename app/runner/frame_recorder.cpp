#include "app/runner/frame_recorder.hpp"

#include <filesystem>
#include <system_error>

#include "engine/render/ffmpeg_video_sink.hpp"
#include "engine/render/png_sequence_sink.hpp"

namespace pushsim::app {
namespace {

// a missing mesh fails before the first frame, not in the middle of a run
void preloadMeshes(engine::GlRenderer& renderer, const control::Model& model) {
  for (const control::Geometry& g : model.visuals) {
    if (g.shape.type == control::Shape::Type::Mesh) renderer.preloadMesh(g.shape.mesh_path);
  }
}

}  // namespace

FrameRecorder::FrameRecorder(const SimLoop& loop, const VideoOptions& options)
    : options_(options),
      clock_(options.fps, loop.scenario().world.dt),
      pipeline_([this](const engine::ImageRgb8& image, int copies) {
        for (int i = 0; i < copies; ++i) {
          for (auto& sink : sinks_) sink->write(image);
        }
      }) {
  preloadMeshes(renderer_, loop.model());
  if (!options_.video.empty()) {
    // as --out and --frames, the video's folder is made when missing (`run --out DIR --video
    // DIR/video.mp4` on a fresh DIR); the sink reports a folder that cannot be made
    const std::filesystem::path folder = options_.video.parent_path();
    std::error_code ec;
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
    engine::FfmpegVideoDef def;
    def.width = options_.width;
    def.height = options_.height;
    def.fps = options_.fps;
    sinks_.push_back(std::make_unique<engine::FfmpegVideoSink>(options_.video, def));
  }
  if (!options_.frames_dir.empty()) {
    sinks_.push_back(std::make_unique<engine::PngSequenceSink>(options_.frames_dir));
  }
  renderFrames(loop, clock_.framesDueAt(loop.ticks()));
}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::renderFrames(const SimLoop& loop, int count) {
  if (count <= 0) return;
  buildScene(loop, options_.camera, options_.overlays, scene_);
  renderer_.render(scene_, options_.width, options_.height);
  renderer_.readRaw(raw_);
  pipeline_.push(raw_, count);
  frames_ += count;
}

void FrameRecorder::onTick(const SimLoop& loop) {
  renderFrames(loop, clock_.framesDueAt(loop.ticks()));
}

void FrameRecorder::finish() {
  pipeline_.finish();
  for (auto& sink : sinks_) sink->finish();
}

engine::ImageRgb8 renderSnapshot(const SimLoop& loop, const engine::CameraPresetDef& camera,
                                 int width, int height, const SceneOverlays& overlays) {
  engine::EglContext context;
  engine::GlRenderer renderer;
  preloadMeshes(renderer, loop.model());
  engine::Scene scene;
  buildScene(loop, camera, overlays, scene);
  return renderer.renderImage(scene, width, height);
}

}  // namespace pushsim::app
