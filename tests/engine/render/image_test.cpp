#include "engine/render/image.hpp"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <fstream>
#include <iterator>

namespace pushsim::engine {
namespace {

ImageRgb8 gradient(int w, int h) {
  ImageRgb8 image;
  image.resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x + y);
    }
  }
  return image;
}

TEST(Image, PngRoundTripsPixelsWithTheTopRowFirst) {
  const ImageRgb8 image = gradient(37, 21);
  const std::string png = encodePng(image);
  int w = 0, h = 0, channels = 0;
  unsigned char* decoded = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                 static_cast<int>(png.size()), &w, &h, &channels, 3);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(w, 37);
  EXPECT_EQ(h, 21);
  EXPECT_TRUE(std::equal(image.rgb.begin(), image.rgb.end(), decoded));
  stbi_image_free(decoded);
}

TEST(Image, WritePngIsAtomicAndNamesBadPaths) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "image_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "shot.png";
  writePng(path, gradient(8, 8));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, encodePng(gradient(8, 8)));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
  try {
    writePng(dir / "missing_dir" / "x.png", gradient(2, 2));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing_dir"), std::string::npos);
  }
  ImageRgb8 bad;
  bad.width = 4;
  bad.height = 4;
  EXPECT_THROW(encodePng(bad), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::engine
