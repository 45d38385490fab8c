#include "engine/render/ffmpeg_video_sink.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>

namespace pushsim::engine {
namespace {

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "ffmpeg_sink_test";
  std::filesystem::create_directories(dir);
  return dir;
}

// a moving bar, so the encoder sees real content
ImageRgb8 frame(int w, int h, int k) {
  ImageRgb8 image;
  image.resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.at(x, y);
      const bool bar = std::abs(x - 8 * k) < 12;
      p[0] = bar ? 250 : static_cast<std::uint8_t>(y);
      p[1] = bar ? 40 : static_cast<std::uint8_t>(x);
      p[2] = 90;
    }
  }
  return image;
}

// key=value lines of ffprobe's report on the first video stream and the container
std::map<std::string, std::string> probe(const std::filesystem::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames:format=duration "
      "-of default=noprint_wrappers=1 '" + video.string() + "' 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::map<std::string, std::string> values;
  if (pipe == nullptr) return values;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq != std::string::npos) values[s.substr(0, eq)] = s.substr(eq + 1);
  }
  ::pclose(pipe);
  return values;
}

TEST(FfmpegVideoSink, WritesAnH264Mp4ThatFfprobeReads) {
  const auto path = tempDir() / "one_second.mp4";
  std::filesystem::remove(path);
  FfmpegVideoDef def;
  def.width = 320;
  def.height = 240;
  def.fps = 30.0;
  {
    FfmpegVideoSink sink(path, def);
    for (int k = 0; k < 30; ++k) {
      sink.write(frame(320, 240, k));
      // nothing appears under the final name before finish()
      if (k == 10) {
        EXPECT_FALSE(std::filesystem::exists(path));
      }
    }
    sink.finish();
    EXPECT_EQ(sink.framesWritten(), 30);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  const auto info = probe(path);
  ASSERT_TRUE(info.count("nb_read_frames")) << "ffprobe gave no frame count";
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(info.at("width"), "320");
  EXPECT_EQ(info.at("height"), "240");
  EXPECT_EQ(info.at("nb_read_frames"), "30");
  EXPECT_NEAR(std::stod(info.at("duration")), 1.0, 0.05);
  for (const auto& entry : std::filesystem::directory_iterator(tempDir())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(FfmpegVideoSink, AbandonedVideoLeavesNoFile) {
  const auto path = tempDir() / "abandoned.mp4";
  std::filesystem::remove(path);
  FfmpegVideoDef def;
  def.width = 64;
  def.height = 64;
  {
    FfmpegVideoSink sink(path, def);
    sink.write(frame(64, 64, 0));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(tempDir())) {
    EXPECT_EQ(entry.path().filename().string().find("abandoned"), std::string::npos) << entry.path();
  }
}

TEST(FfmpegVideoSink, MissingProgramIsAClearError) {
  FfmpegVideoDef def;
  def.program = "pushsim-no-such-ffmpeg";
  try {
    FfmpegVideoSink sink(tempDir() / "never.mp4", def);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pushsim-no-such-ffmpeg"), std::string::npos) << what;
    EXPECT_NE(what.find("ffmpeg"), std::string::npos) << what;
  }
}

TEST(FfmpegVideoSink, FailingEncoderReportsItsMessage) {
  FfmpegVideoDef def;
  def.width = 64;
  def.height = 64;
  def.preset = "no-such-preset";
  const auto path = tempDir() / "bad_preset.mp4";
  try {
    FfmpegVideoSink sink(path, def);
    for (int k = 0; k < 200; ++k) sink.write(frame(64, 64, k));
    sink.finish();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_preset.mp4"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(FfmpegVideoSink, RejectsBadSizesAndFrames) {
  FfmpegVideoDef odd;
  odd.width = 641;
  EXPECT_THROW(FfmpegVideoSink(tempDir() / "odd.mp4", odd), std::invalid_argument);
  FfmpegVideoDef no_fps;
  no_fps.fps = 0.0;
  EXPECT_THROW(FfmpegVideoSink(tempDir() / "fps.mp4", no_fps), std::invalid_argument);
  EXPECT_THROW(FfmpegVideoSink(tempDir() / "no_such_dir" / "x.mp4"), std::runtime_error);
  FfmpegVideoDef def;
  def.width = 64;
  def.height = 64;
  FfmpegVideoSink sink(tempDir() / "wrong_frame.mp4", def);
  EXPECT_THROW(sink.write(frame(32, 32, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
