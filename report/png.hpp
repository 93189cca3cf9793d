#pragma once
// Images for a self-contained report: PNG encoded with zlib (no image library
// to load), carried inline as data: URIs.
#include <cstdint>
#include <string>
#include <vector>

namespace terrace {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major from the top-left
  RgbImage() = default;
  RgbImage(int w, int h, Rgb fill = {}) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  Rgb& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

std::string encodePng(const RgbImage& image);  // 8-bit RGB, no interlace
std::string base64(const std::string& bytes);
std::string pngDataUri(const RgbImage& image);  // "data:image/png;base64,..."

// Viridis (matplotlib's), t in [0, 1].
Rgb viridis(double t);

}  // namespace terrace
