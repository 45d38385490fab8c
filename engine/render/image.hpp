#pragma once
// An 8-bit RGB image with rows stored top-down, as image files and video encoders expect.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pushsim::engine {

struct ImageRgb8 {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes; row 0 is the top row

  /// Pointer to the pixel at column x, row y (from the top). @pre 0 <= x < width, 0 <= y < height
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  /// Sets the size; keeps the allocation when the size is unchanged.
  void resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(static_cast<std::size_t>(w) * h * 3);
  }
};

/// The image as PNG bytes. @throws std::invalid_argument for an empty or inconsistent image.
std::string encodePng(const ImageRgb8& image);

/// Writes a PNG atomically (temporary file, then rename).
/// @throws std::runtime_error naming the path if it cannot be written.
void writePng(const std::filesystem::path& path, const ImageRgb8& image);

}  // namespace pushsim::engine
