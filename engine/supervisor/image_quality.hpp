#pragma once
// The quality of one depth image, from its pixels alone (the supervisor's
// depth_degraded): how rough it is against the camera's own noise model, and
// how much of it went dark since the camera's previous image.
//   roughness: the median, over the pixels whose 5-point stencil is valid, of
//     |∇²z| / z² (z the depth [m]). White noise of σ z² per pixel gives
//     0.674 · √20 · σ = 3.0 σ (kRoughnessPerSigma): measured 3.05–3.3 σ on every
//     course (the scene's own curvature is rarer than half the pixels). Noise
//     raises it, a blur (a mean along a segment) lowers it below the sensor's floor.
//   new_holes: the share of pixels valid in the previous image and invalid now —
//     nominal: the dropout and the edges the motion moves, ≤ 6.2 % per image on the
//     courses; sunlight's patches take 12–16 % at once.
#include <cstdint>
#include <vector>

#include "engine/msgs/foxglove/RawImage.pb.h"

namespace terrace {

inline constexpr double kRoughnessPerSigma = 3.0;

struct ImageQuality {
  double roughness = 0.0;  // [1/m]; 0 without a valid stencil
  double new_holes = 0.0;  // [0, 1]; 0 without a previous image of the same size
};

// `valid` holds the camera's previous image's valid pixels (one byte each) and
// is replaced by this image's. An image that is not 16UC1 (millimetres) or
// whose data is short is judged as it is: zero roughness, no holes.
ImageQuality judgeDepthImage(const foxglove::RawImage& img, std::vector<std::uint8_t>& valid);

}  // namespace terrace
