#pragma once
// An offscreen colour view of a scene (OSMesa, like the depth cameras): flat
// shaded triangles seen from an eye point, for the images of a report. Not
// part of a run: nothing it draws reaches a log.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace terrace {

using Rgb8 = std::array<std::uint8_t, 3>;

struct ColouredMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Rgb8> colours;  // one per triangle
  void add(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Rgb8& colour);
};

struct ViewPose {
  Eigen::Vector3d eye, target, up = Eigen::Vector3d::UnitZ();
  double vfov_deg = 40.0;
  double near = 0.05, far = 60.0;
};

// Renders `mesh` into width x height RGB pixels (row-major from the top-left).
// Each triangle is lit by a light from above and behind the eye (Lambert plus
// ambient), with its colour as the albedo; the background is a pale sky.
// Throws std::runtime_error when OSMesa is missing or fails.
std::vector<Rgb8> renderColourView(const ColouredMesh& mesh, const ViewPose& view, int width, int height);

}  // namespace terrace
