#include "engine/supervisor/image_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace terrace {

ImageQuality judgeDepthImage(const foxglove::RawImage& img, std::vector<std::uint8_t>& valid) {
  ImageQuality q;
  const std::size_t w = img.width(), h = img.height(), n = w * h;
  const std::string& data = img.data();
  if (img.encoding() != "16UC1" || img.step() != 2 * w || data.size() < 2 * n) {
    valid.clear();
    return q;
  }
  // Little-endian millimetres, as the camera writes them (engine/camera).
  const auto depth = [&](std::size_t i) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(data[2 * i]) | static_cast<unsigned char>(data[2 * i + 1]) << 8);
  };
  std::vector<std::uint8_t> now(n);
  for (std::size_t i = 0; i < n; ++i) now[i] = depth(i) != 0;
  if (valid.size() == n) {
    std::size_t dark = 0;
    for (std::size_t i = 0; i < n; ++i) dark += valid[i] && !now[i];
    q.new_holes = static_cast<double>(dark) / static_cast<double>(n);
  }
  std::vector<double> rough;
  rough.reserve(n);
  for (std::size_t y = 1; y + 1 < h; ++y)
    for (std::size_t x = 1; x + 1 < w; ++x) {
      const std::size_t i = y * w + x;
      if (!now[i] || !now[i - 1] || !now[i + 1] || !now[i - w] || !now[i + w]) continue;
      const double z = 1e-3 * depth(i);
      const double lap = 1e-3 * (static_cast<double>(depth(i - 1)) + depth(i + 1) + depth(i - w) + depth(i + w) - 4.0 * depth(i));
      rough.push_back(std::fabs(lap) / (z * z));
    }
  if (!rough.empty()) {
    const auto mid = rough.begin() + static_cast<std::ptrdiff_t>(rough.size() / 2);
    std::nth_element(rough.begin(), mid, rough.end());
    q.roughness = *mid;
  }
  valid.swap(now);
  return q;
}

}  // namespace terrace
