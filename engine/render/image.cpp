#include "engine/render/image.hpp"

#include <stb/stb_image_write.h>

#include <stdexcept>

#include "engine/log/atomic_file.hpp"

namespace pushsim::engine {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<std::size_t>(size));
}

}  // namespace

std::string encodePng(const ImageRgb8& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("encodePng: image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " px has " +
                                std::to_string(image.rgb.size()) + " bytes");
  }
  std::string bytes;
  if (stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0) {
    throw std::runtime_error("encodePng: stb_image_write failed");
  }
  return bytes;
}

void writePng(const std::filesystem::path& path, const ImageRgb8& image) {
  writeFileAtomic(path, encodePng(image));
}

}  // namespace pushsim::engine
