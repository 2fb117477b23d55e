#include "lgp/render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "lgp/core/file.hpp"

namespace lgp::render {

void writePng(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4)
    throw std::runtime_error("writePng " + path + ": image is empty or has " +
                             std::to_string(img.rgba.size()) + " bytes for " +
                             std::to_string(img.width) + "x" + std::to_string(img.height));
  // Opaque images (every render) are stored as RGB: a quarter smaller, and readPng gives the
  // same RGBA bytes back.
  bool opaque = true;
  for (std::size_t i = 3; i < img.rgba.size() && opaque; i += 4) opaque = img.rgba[i] == 255;
  std::vector<std::uint8_t> rgb;
  if (opaque) {
    rgb.reserve(img.rgba.size() / 4 * 3);
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      rgb.insert(rgb.end(), img.rgba.begin() + i, img.rgba.begin() + i + 3);
  }
  const int channels = opaque ? 3 : 4;
  const std::uint8_t* data = opaque ? rgb.data() : img.rgba.data();
  // Encoded in memory, then written by the one checked writer (a full disk is an error, never
  // a truncated file in place of the old one).
  std::string png;
  auto append = [](void* context, void* bytes, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(bytes),
                                               static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, img.width, img.height, channels, data,
                              img.width * channels))
    throw std::runtime_error("writePng " + path + ": the PNG encoder failed");
  writeFileAtomic(path, png);
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    const char* reason = stbi_failure_reason();
    throw std::runtime_error("readPng " + path + ": " + (reason ? reason : "unknown error"));
  }
  Image img(w, h);
  std::copy(data, data + img.rgba.size(), img.rgba.begin());
  stbi_image_free(data);
  return img;
}

}  // namespace lgp::render
