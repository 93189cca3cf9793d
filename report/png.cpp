#include "report/png.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace terrace {
namespace {

void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  put32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

}  // namespace

std::string encodePng(const RgbImage& im) {
  if (im.width <= 0 || im.height <= 0 || im.pixels.size() != static_cast<std::size_t>(im.width) * im.height)
    throw std::invalid_argument("encodePng: image size does not match its pixels");
  std::string raw;
  raw.reserve(static_cast<std::size_t>(im.height) * (1 + 3 * im.width));
  for (int y = 0; y < im.height; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < im.width; ++x) {
      const Rgb& p = im.pixels[static_cast<std::size_t>(y) * im.width + x];
      raw.push_back(static_cast<char>(p.r)), raw.push_back(static_cast<char>(p.g)), raw.push_back(static_cast<char>(p.b));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6) !=
      Z_OK)
    throw std::runtime_error("encodePng: zlib compress2 failed");
  z.resize(size);
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(im.width));
  put32(ihdr, static_cast<std::uint32_t>(im.height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bit, RGB, deflate, adaptive filters, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = (static_cast<std::uint8_t>(in[i]) << 16) | (static_cast<std::uint8_t>(in[i + 1]) << 8) |
                            static_cast<std::uint8_t>(in[i + 2]);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i < in.size()) {
    std::uint32_t v = static_cast<std::uint8_t>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<std::uint8_t>(in[i + 1]) << 8;
    out += k[v >> 18], out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string pngDataUri(const RgbImage& image) { return "data:image/png;base64," + base64(encodePng(image)); }

Rgb viridis(double t) {
  // Nine samples of matplotlib's viridis, linearly interpolated.
  static const std::array<std::array<double, 3>, 9> c = {{{68, 1, 84},
                                                          {71, 44, 122},
                                                          {59, 81, 139},
                                                          {44, 113, 142},
                                                          {33, 144, 141},
                                                          {39, 173, 129},
                                                          {92, 200, 99},
                                                          {170, 220, 50},
                                                          {253, 231, 37}}};
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * (c.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), c.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb out;
  out.r = static_cast<std::uint8_t>(std::lround(c[i][0] + f * (c[i + 1][0] - c[i][0])));
  out.g = static_cast<std::uint8_t>(std::lround(c[i][1] + f * (c[i + 1][1] - c[i][1])));
  out.b = static_cast<std::uint8_t>(std::lround(c[i][2] + f * (c[i + 1][2] - c[i][2])));
  return out;
}

}  // namespace terrace
