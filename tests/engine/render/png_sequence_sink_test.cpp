#include "engine/render/png_sequence_sink.hpp"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

namespace pushsim::engine {
namespace {

ImageRgb8 solid(int w, int h, std::uint8_t value) {
  ImageRgb8 image;
  image.resize(w, h);
  std::fill(image.rgb.begin(), image.rgb.end(), value);
  return image;
}

TEST(PngSequenceSink, WritesNumberedFramesInOrder) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "png_sequence" / "nested";
  std::filesystem::remove_all(dir);
  PngSequenceSink sink(dir);
  for (int k = 0; k < 3; ++k) sink.write(solid(6, 4, static_cast<std::uint8_t>(50 * k)));
  sink.finish();
  EXPECT_EQ(sink.framesWritten(), 3);
  EXPECT_EQ(sink.framePath(2).filename().string(), "frame_000002.png");
  for (int k = 0; k < 3; ++k) {
    int w = 0, h = 0, c = 0;
    unsigned char* data = stbi_load(sink.framePath(k).c_str(), &w, &h, &c, 3);
    ASSERT_NE(data, nullptr) << sink.framePath(k);
    EXPECT_EQ(w, 6);
    EXPECT_EQ(data[0], 50 * k);
    stbi_image_free(data);
  }
  EXPECT_FALSE(std::filesystem::exists(sink.framePath(3)));
  EXPECT_THROW(sink.write(solid(4, 4, 0)), std::invalid_argument);
}

TEST(PngSequenceSink, UncreatableDirectoryIsAnErrorNamingIt) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "png_sequence_file";
  { std::FILE* f = std::fopen(file.c_str(), "w"); std::fclose(f); }
  try {
    PngSequenceSink sink(file / "frames");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("png_sequence_file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::engine
