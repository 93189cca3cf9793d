#pragma once
// An offscreen depth camera: the terrain mesh rendered with OSMesa (Mesa's
// software rasteriser, no display or GPU), read back as metric depth, with a
// seeded noise model. libOSMesa is dlopen()ed by the first camera (it brings
// LLVM; programs that never render do not load it); a missing library is a
// std::runtime_error naming the package.
//
// Determinism: Mesa's llvmpipe rasterises on worker threads by default. Before
// the first OSMesa context of the process is created, DepthCamera sets the
// environment variable LP_NUM_THREADS=0 (overwriting any value), so all
// rendering happens on the calling thread. It also sets
// MESA_SHADER_CACHE_DISABLE=true: otherwise Mesa starts a disk-cache writer
// thread ("disk$0") and writes compiled shaders under ~/.cache. With both, the
// process has no thread besides the caller's (tested). The noise comes from the camera's
// own terrace::Rng; a fixed number of draws is taken per pixel per frame (see
// render()), so the stream position depends only on the number of frames.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/rng.hpp"

namespace terrace {

// Pinhole intrinsics in pixels. Pixel (u, v) = (column, row from the top) has
// its centre at image coordinates (u, v); a camera-frame point (x, y, z)
// projects to u = fx·x/z + cx, v = fy·y/z + cy.
// Defaults: 64 x 48 with an 87° x 58° field of view (an Intel RealSense D435
// depth stream's FOV, downscaled): fx = 32 / tan(43.5°), fy = 24 / tan(29°),
// centred principal point; range 0.1 m .. 5 m.
struct CameraIntrinsics {
  int width = 64, height = 48;
  double fx = 33.7209640089908, fy = 43.29714612651417;
  double cx = 31.5, cy = 23.5;
  double near = 0.1, far = 5.0;

  // Centred principal point, focal lengths from the full horizontal / vertical FOV.
  static CameraIntrinsics fromFov(int width, int height, double hfov_deg, double vfov_deg, double near = 0.1,
                                  double far = 5.0);
};

// σ(z) = stddev_per_m2 · z² (additive Gaussian on the metric depth), and the
// probability that a pixel returns nothing (NaN).
struct DepthNoise {
  double stddev_per_m2 = 0.0;
  double dropout = 0.0;
};

// Points in the camera frame for all finite pixels of a depth image (row-major,
// k.width·k.height values), row-major order. Throws std::invalid_argument on a
// size mismatch.
void depthPointCloud(const CameraIntrinsics& k, const std::vector<float>& depth, std::vector<Eigen::Vector3f>& points);

// The OpenGL version and renderer of the libOSMesa this process loaded, e.g.
// "4.5 (Compatibility Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)"
// (the renderer names llvmpipe's vector width); empty before the first camera.
std::string loadedMesaVersion();

class DepthCamera {
 public:
  DepthCamera(const TriangleMesh& world, const CameraIntrinsics& k, const DepthNoise& noise, std::uint64_t seed);
  ~DepthCamera();
  DepthCamera(const DepthCamera&) = delete;
  DepthCamera& operator=(const DepthCamera&) = delete;

  // Renders depth from a camera pose (world <- camera; the camera looks along
  // +z, x right, y down: the usual optical frame) into metric depth per pixel,
  // row-major from the top-left, width·height values (NaN = no return: nothing
  // within [near, far), or dropout). Depth is the z coordinate in the camera
  // frame, not the ray length. When noise is enabled, every pixel (valid or
  // not) takes one uniform (dropout) and one normal draw, in row-major order.
  void render(const Eigen::Isometry3d& world_T_camera, std::vector<float>& depth);

  // depthPointCloud with this camera's intrinsics.
  void pointCloud(const std::vector<float>& depth, std::vector<Eigen::Vector3f>& points) const {
    depthPointCloud(k_, depth, points);
  }

  const CameraIntrinsics& intrinsics() const { return k_; }

  // Snapshot state (engine/core/archive.hpp): the noise generator's.
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("DepthCamera");
    a(s.rng_);
  }

 private:
  struct Gl;
  CameraIntrinsics k_;
  DepthNoise noise_;
  Rng rng_;
  std::vector<float> vertices_;           // x y z, packed for glVertexPointer
  std::vector<unsigned int> indices_;     // 3 per triangle
  std::unique_ptr<Gl> gl_;
};

}  // namespace terrace
