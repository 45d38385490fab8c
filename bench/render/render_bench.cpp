// Speed of the headless video path at 720p on this machine's software GL (llvmpipe):
//   BM_RenderReadback   render + readback of the humanoid-beside-a-wall frame (goal >= 100 fps),
//                       fixed camera (as the Side and Front presets of videos), so from the
//                       second frame on the background cache serves the walls, ground and sky;
//                       cpu_ms_all_threads is the CPU time of every thread per frame
//   BM_RenderReadbackMovingCamera  the same with the camera following the CoM, which moves
//                       every frame: the whole frame is drawn every time
//   BM_FirstFrame       a new renderer's first frame (shader compilation, mesh loading)
//   BM_FrameGeometry    the CPU part before any GL call (DrawList, world-space streams)
//   BM_ResolveFrame     the readback conversion: flip, RGBA -> RGB, edge filter
//   BM_FfmpegSink       H.264 encoding throughput of the ffmpeg pipe at 720p, 30 fps
//   BM_ExportVideo      render + readback + encode, the whole video export
// Run: build/bench/render/render_bench --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true     (the median row is the figure to quote)
// Write a sample frame instead: render_bench --write_sample=frame.png
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "bench/render/bench_scene.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/egl_context.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/ffmpeg_video_sink.hpp"
#include "engine/render/frame_geometry.hpp"
#include "engine/render/edge_aa.hpp"
#include "engine/render/frame_pipeline.hpp"
#include "engine/render/gl_renderer.hpp"

namespace pushsim::bench {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr int kSceneFrames = 60;  // two seconds of motion at 30 fps, cycled

// CPU time of the whole process, every thread (llvmpipe's rasterizer threads too) [ms]
double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto ms = [](const timeval& t) {
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec);
  };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

std::vector<engine::Scene>& scenes() {
  static std::vector<engine::Scene> all = [] {
    HumanoidScene humanoid;
    std::vector<engine::Scene> v;
    for (int k = 0; k < kSceneFrames; ++k) v.push_back(humanoid.at(k / 30.0));
    return v;
  }();
  return all;
}

// the same frames seen from the FollowCom camera, which moves with the CoM every frame
std::vector<engine::Scene>& movingCameraScenes() {
  static std::vector<engine::Scene> all = [] {
    std::vector<engine::Scene> v = scenes();
    engine::CameraPresetDef follow = engine::defaultCameraPresetDef();
    follow.preset = engine::CameraPreset::FollowCom;
    for (engine::Scene& scene : v) scene.camera = engine::presetCamera(follow, scene.p_WCom.value());
    return v;
  }();
  return all;
}

engine::GlRendererDef defFor(const benchmark::State& state) {
  engine::GlRendererDef def;
  def.antialiasing = static_cast<engine::AntiAliasing>(state.range(0));
  def.shadows = state.range(1) != 0;
  return def;
}

const char* aaName(std::int64_t mode) {
  switch (static_cast<engine::AntiAliasing>(mode)) {
    case engine::AntiAliasing::None: return "no AA";
    case engine::AntiAliasing::EdgeFilter: return "edge filter";
    case engine::AntiAliasing::Msaa4: return "MSAA 4x";
  }
  return "?";
}

void renderReadback(benchmark::State& state, const std::vector<engine::Scene>& frames) {
  engine::GlRenderer renderer(defFor(state));
  engine::ImageRgb8 image;
  // one frame first: loading the mesh files and llvmpipe's shader compilation stay out of the figure
  renderer.render(frames[0], kWidth, kHeight);
  renderer.readRgb(image);
  std::size_t k = 0;
  const double cpu_start = processCpuMs();
  for (auto _ : state) {
    renderer.render(frames[k++ % frames.size()], kWidth, kHeight);
    renderer.readRgb(image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  // the whole process's CPU per frame: what the frame costs on a shared machine
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpu_start) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["draw_calls"] = renderer.stats().draw_calls;
  state.counters["triangles"] = static_cast<double>(renderer.stats().triangles);
  state.counters["shapes"] = renderer.stats().instances;
  state.SetLabel(std::string(aaName(state.range(0))) + (state.range(1) ? ", shadows" : ", no shadows"));
}

// the same frames with the conversion on a FramePipeline worker, as the video export runs
// them: each iteration renders and reads back frame k while the worker converts frame k-1;
// the figure is the time between frames (throughput), the latency is one frame more
void renderReadbackPipelined(benchmark::State& state, const std::vector<engine::Scene>& frames) {
  engine::GlRenderer renderer(defFor(state));
  engine::RawFrame raw;
  long delivered = 0;
  const int threads = state.range(2) > 0 ? static_cast<int>(state.range(2)) : 1;
  engine::FramePipeline pipeline(
      [&](const engine::ImageRgb8& image, int) {
        benchmark::DoNotOptimize(image.rgb.data());
        ++delivered;
      },
      threads);
  renderer.render(frames[0], kWidth, kHeight);
  renderer.readRaw(raw);
  pipeline.push(raw);
  pipeline.finish();
  std::size_t k = 0;
  const double cpu_start = processCpuMs();
  for (auto _ : state) {
    renderer.render(frames[k++ % frames.size()], kWidth, kHeight);
    renderer.readRaw(raw);
    pipeline.push(raw);
  }
  pipeline.finish();
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpu_start) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(aaName(state.range(0))) + (state.range(1) ? ", shadows" : ", no shadows") +
                 ", pipelined, " + std::to_string(threads) + " conversion thread(s)");
}

void BM_RenderReadback(benchmark::State& state) { renderReadback(state, scenes()); }
BENCHMARK(BM_RenderReadback)
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 1})
    ->Args({static_cast<int>(engine::AntiAliasing::None), 1})
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 0})
    ->Args({static_cast<int>(engine::AntiAliasing::Msaa4), 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderReadbackPipelined(benchmark::State& state) { renderReadbackPipelined(state, scenes()); }
BENCHMARK(BM_RenderReadbackPipelined)
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 1, 1})
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderReadbackPipelinedMovingCamera(benchmark::State& state) {
  renderReadbackPipelined(state, movingCameraScenes());
}
BENCHMARK(BM_RenderReadbackPipelinedMovingCamera)
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderReadbackMovingCamera(benchmark::State& state) { renderReadback(state, movingCameraScenes()); }
BENCHMARK(BM_RenderReadbackMovingCamera)
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 1})
    ->Args({static_cast<int>(engine::AntiAliasing::None), 1})
    ->Args({static_cast<int>(engine::AntiAliasing::EdgeFilter), 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// a renderer's first frame: shader compilation (GL and llvmpipe's JIT), mesh files loaded
// from disk (100-210 ms measured). Before BM_RenderReadback rendered a frame ahead of its
// timed loop, this one-off cost was spread over that loop's few dozen iterations and
// inflated its figure.
void BM_FirstFrame(benchmark::State& state) {
  engine::ImageRgb8 image;
  for (auto _ : state) {
    engine::GlRenderer renderer;
    renderer.render(scenes()[0], kWidth, kHeight);
    renderer.readRgb(image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}
BENCHMARK(BM_FirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// the CPU part of a frame before any GL call: DrawList and the world-space vertex streams
void BM_FrameGeometry(benchmark::State& state) {
  engine::MeshLibrary meshes;
  engine::DrawList list;
  engine::FrameGeometry geometry;
  const std::vector<engine::Scene>& frames = scenes();
  std::size_t k = 0;
  for (auto _ : state) {
    const engine::Scene& scene = frames[k++ % frames.size()];
    engine::buildDrawList(scene, list);
    engine::buildFrameGeometry(list, meshes, engine::frameView(scene.camera, kHeight), scene.light.towards_light_W,
                               geometry);
    benchmark::DoNotOptimize(geometry.vertices.data());
  }
  state.counters["vertices"] = static_cast<double>(geometry.vertices.size());
  state.counters["triangles"] = static_cast<double>(geometry.indices.size() / 3);
}
BENCHMARK(BM_FrameGeometry)->Unit(benchmark::kMillisecond);

// the readback conversion of a rendered 720p frame: flip, RGBA -> RGB, and the edge filter
void BM_ResolveFrame(benchmark::State& state) {
  engine::GlRenderer renderer;
  renderer.render(scenes()[59], kWidth, kHeight);
  engine::ImageRgb8 image;
  renderer.readRgb(image);
  // back to the bottom-up RGBA that glReadPixels gives, with the surface tags of a real frame
  std::vector<std::uint8_t> rgba = renderer.lastReadback();
  std::vector<std::uint8_t> luma;
  const bool antialias = state.range(0) != 0;
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    engine::resolveFrame(rgba.data(), kWidth, kHeight, antialias, {}, image, luma, threads);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.SetLabel(std::string(antialias ? "edge filter" : "convert only") + ", " + std::to_string(threads) + " threads");
}
BENCHMARK(BM_ResolveFrame)->Args({0, 1})->Args({1, 1})->Args({0, 2})->Args({1, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

std::filesystem::path videoPath(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

// 90 frames (3 s of video) per iteration, from frames rendered beforehand
void BM_FfmpegSink(benchmark::State& state) {
  engine::GlRenderer renderer;
  std::vector<engine::ImageRgb8> frames(30);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    renderer.render(scenes()[k], kWidth, kHeight);
    renderer.readRgb(frames[k]);
  }
  engine::FfmpegVideoDef def;
  def.width = kWidth;
  def.height = kHeight;
  def.fps = 30.0;
  constexpr int kFrames = 90;
  for (auto _ : state) {
    engine::FfmpegVideoSink sink(videoPath("pushsim_bench_sink.mp4"), def);
    for (int k = 0; k < kFrames; ++k) sink.write(frames[static_cast<std::size_t>(k) % frames.size()]);
    sink.finish();
  }
  std::filesystem::remove(videoPath("pushsim_bench_sink.mp4"));
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations() * kFrames),
                                             benchmark::Counter::kIsRate);
  state.SetLabel("720p H.264 " + def.preset + " crf " + std::to_string(def.crf));
}
BENCHMARK(BM_FfmpegSink)->Unit(benchmark::kMillisecond)->UseRealTime();

// a 5 s, 30 fps video: 150 frames rendered, read back and encoded
void BM_ExportVideo(benchmark::State& state) {
  engine::GlRenderer renderer;
  engine::ImageRgb8 image;
  engine::FfmpegVideoDef def;
  def.width = kWidth;
  def.height = kHeight;
  constexpr int kFrames = 150;
  for (auto _ : state) {
    engine::FfmpegVideoSink sink(videoPath("pushsim_bench_export.mp4"), def);
    for (int k = 0; k < kFrames; ++k) {
      renderer.render(scenes()[static_cast<std::size_t>(k) % scenes().size()], kWidth, kHeight);
      renderer.readRgb(image);
      sink.write(image);
    }
    sink.finish();
  }
  std::filesystem::remove(videoPath("pushsim_bench_export.mp4"));
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations() * kFrames),
                                             benchmark::Counter::kIsRate);
  state.SetLabel("5 s of video at 30 fps");
}
BENCHMARK(BM_ExportVideo)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pushsim::bench

int main(int argc, char** argv) {
  // one headless context for the whole program
  pushsim::engine::EglContext context;
  for (int i = 1; i < argc; ++i) {
    const char* prefix = "--write_sample=";
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) {
      const std::string path = argv[i] + std::strlen(prefix);
      pushsim::engine::GlRenderer renderer;
      pushsim::engine::writePng(path, renderer.renderImage(pushsim::bench::scenes()[59], 1280, 720));
      std::cout << "wrote " << path << " (" << context.rendererName() << ")\n";
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("gl", context.rendererName());
  benchmark::AddCustomContext("egl_platform", context.platformName());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
