// FramePipeline: frames converted on its worker are the bytes readRgb() gives, delivered in
// order with their copy counts; a sink error reaches the caller's thread.
#include "engine/render/frame_pipeline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "engine/render/egl_context.hpp"
#include "engine/render/gl_renderer.hpp"

namespace pushsim::engine {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 200;

// a ground, a wall, a box that moves from frame to frame and a text line that changes, so
// that consecutive frames differ and the text's sharp rectangles are carried along
Scene frameScene(int k) {
  Scene scene;
  scene.camera.p_WEye = Eigen::Vector3d(2.5, -2.5, 1.5);
  scene.camera.p_WTarget = Eigen::Vector3d(0.0, 0.0, 0.5);
  scene.walls.push_back(makeBox(Eigen::Vector3d(4.0, 0.1, 2.0),
                                Eigen::Isometry3d(Eigen::Translation3d(0.0, 1.0, 1.0)),
                                Rgba{0.2f, 0.3f, 0.8f, 1.0f}));
  scene.bodies.push_back(makeBox(Eigen::Vector3d(0.3, 0.3, 0.6),
                                 Eigen::Isometry3d(Eigen::Translation3d(-0.6 + 0.2 * k, 0.0, 0.3)),
                                 Rgba{0.9f, 0.4f, 0.1f, 1.0f}));
  scene.overlay_lines.push_back("frame " + std::to_string(k));
  return scene;
}

TEST(FramePipeline, DeliversTheBytesOfReadRgbInOrderWithTheirCopies) {
  EglContext context;
  GlRenderer renderer;
  constexpr int kFrames = 6;
  std::vector<ImageRgb8> expected(kFrames);
  for (int k = 0; k < kFrames; ++k) {
    renderer.render(frameScene(k), kWidth, kHeight);
    renderer.readRgb(expected[k]);
  }
  ASSERT_NE(expected[0].rgb, expected[1].rgb);  // the frames differ

  std::vector<ImageRgb8> got;
  std::vector<int> copies;
  FramePipeline pipeline(
      [&](const ImageRgb8& image, int n) {
        got.push_back(image);
        copies.push_back(n);
      },
      2);
  RawFrame raw;
  for (int k = 0; k < kFrames; ++k) {
    renderer.render(frameScene(k), kWidth, kHeight);
    renderer.readRaw(raw);
    EXPECT_FALSE(raw.keep_sharp.empty());  // the text line
    pipeline.push(raw, k % 3);
  }
  pipeline.finish();
  EXPECT_EQ(pipeline.delivered(), kFrames);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_EQ(got[k].width, kWidth);
    EXPECT_EQ(got[k].height, kHeight);
    EXPECT_EQ(got[k].rgb, expected[k].rgb) << "frame " << k;
    EXPECT_EQ(copies[k], k % 3);
  }
}

RawFrame grey(int value) {
  RawFrame raw;
  raw.width = 4;
  raw.height = 3;
  raw.rgba.assign(static_cast<std::size_t>(raw.width) * raw.height * 4, static_cast<std::uint8_t>(value));
  return raw;
}

TEST(FramePipeline, ASinkErrorIsRethrownOnTheCallersThread) {
  int delivered = 0;
  FramePipeline pipeline([&](const ImageRgb8& image, int) {
    if (image.rgb[0] == 2) throw std::runtime_error("sink: disk full");
    ++delivered;
  });
  RawFrame a = grey(1), b = grey(2), c = grey(3);
  pipeline.push(a);
  pipeline.push(b);  // fails on the worker, after this returns
  try {
    pipeline.push(c);
    pipeline.finish();
    ADD_FAILURE() << "the sink's error must reach the caller";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "sink: disk full");
  }
  EXPECT_THROW(pipeline.finish(), std::runtime_error);  // and stays
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(pipeline.delivered(), 1);
}

TEST(FramePipeline, RejectsAMissingDeliverAndZeroThreads) {
  EXPECT_THROW(FramePipeline(FramePipeline::Deliver{}), std::invalid_argument);
  EXPECT_THROW(FramePipeline([](const ImageRgb8&, int) {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
