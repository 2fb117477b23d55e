#pragma once
// An RGBA8 image in memory and its PNG file form. Used for framebuffer readback, golden-image
// tests and screenshots; PNG coding goes through stb (libstb), kept inside image.cpp.

#include <cstdint>
#include <string>
#include <vector>

namespace lgp::render {

/// 8-bit RGBA pixels, rows stored top row first (the PNG and screen convention, not GL's).
struct Image {
  int width = 0;                   // pixels
  int height = 0;                  // pixels
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  bool empty() const { return width <= 0 || height <= 0; }
  /// Pointer to the 4 bytes of pixel (x, y), y counted from the top.
  std::uint8_t* at(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  const std::uint8_t* at(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

/// Writes img as a PNG (RGB when opaque) with lgp::writeFileAtomic: a failure (a full disk)
/// leaves no half file and the old one in place. Throws std::runtime_error naming the path when
/// the image is empty or inconsistent, lgp::InputError (field "output") when the file cannot be
/// written.
void writePng(const std::string& path, const Image& img);

/// Reads any PNG stb understands, converted to RGBA8. Throws std::runtime_error naming the path
/// and stb's reason when the file is missing or not an image.
Image readPng(const std::string& path);

}  // namespace lgp::render
