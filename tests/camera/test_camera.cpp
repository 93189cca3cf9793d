// Depth camera (engine/camera): OSMesa renders of the simulator's terrain,
// checked against the intrinsics and TerrainModel::heightAt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "engine/camera/depth_camera.hpp"
#include "engine/camera/terrain_mesh.hpp"
#include "engine/core/archive.hpp"
#include "engine/sim/terrain.hpp"

#include "tests/camera/scene_fixtures.hpp"

using namespace terrace;
using namespace terrace::fixtures;

namespace {

Eigen::Isometry3d lookingDown(double height) {
  return cameraPose({0, 0, height}, {0, 0, -1}, {1, 0, 0});
}

std::size_t countFinite(const std::vector<float>& d) {
  return static_cast<std::size_t>(std::count_if(d.begin(), d.end(), [](float z) { return std::isfinite(z); }));
}

}  // namespace

TEST(TerrainMesh, PrimitiveTriangleCounts) {
  TerrainFeature box = fixtures::box({1, 2, 0.05}, {0.4, 0.6, 0.1});
  box.yaw_deg = 30;
  TerrainFeature hf;
  hf.type = TerrainFeature::Type::Heightfield;
  hf.rows = 3;
  hf.cols = 4;
  hf.heights.assign(12, 0.2);
  const Terrain t = terrainOf({plane(0.0), box, hf});
  const TerrainModel model(t);
  const TriangleMesh m = terrainMesh(model);
  EXPECT_EQ(m.triangles.size(), 2u + 12u + 2u * 2u * 3u);
  EXPECT_EQ(m.vertices.size(), 4u + 8u + 12u);
  // Box corners: the top ones at z = 0.1, rotated by the yaw about the centre.
  int top = 0;
  for (int i = 4; i < 12; ++i) {
    const Eigen::Vector3f& v = m.vertices[i];
    EXPECT_NEAR(std::hypot(v.x() - 1.0, v.y() - 2.0), std::hypot(0.2, 0.3), 1e-6);
    top += std::fabs(v.z() - 0.1f) < 1e-6f;
  }
  EXPECT_EQ(top, 4);
  // The plane's square is 40 m wide.
  EXPECT_FLOAT_EQ(m.vertices[0].x(), -20.0f);
  EXPECT_FLOAT_EQ(m.vertices[2].y(), 20.0f);
}

TEST(DepthCamera, DefaultIntrinsicsMatchTheDocumentedFov) {
  const CameraIntrinsics k;
  const CameraIntrinsics f = CameraIntrinsics::fromFov(64, 48, 87.0, 58.0);
  EXPECT_NEAR(k.fx, f.fx, 1e-9);
  EXPECT_NEAR(k.fy, f.fy, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, f.cx);
  EXPECT_DOUBLE_EQ(k.cy, f.cy);
}

// 1. Flat ground, camera 1 m above it looking straight down.
TEST(DepthCamera, FlatGroundLookingDown) {
  const Terrain t = terrainOf({plane(0.0)});
  const TerrainModel model(t);
  const CameraIntrinsics k;
  DepthCamera cam(terrainMesh(model), k, DepthNoise{}, 1);
  const Eigen::Isometry3d T = lookingDown(1.0);
  std::vector<float> depth;
  cam.render(T, depth);
  ASSERT_EQ(depth.size(), static_cast<std::size_t>(k.width * k.height));
  for (std::size_t i = 0; i < depth.size(); ++i) ASSERT_NEAR(depth[i], 1.0, 1e-3) << "pixel " << i;

  std::vector<Eigen::Vector3f> pts;
  cam.pointCloud(depth, pts);
  ASSERT_EQ(pts.size(), depth.size());
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Eigen::Vector3f& p : pts) {
    const Eigen::Vector3d w = T * p.cast<double>();
    ASSERT_NEAR(w.z(), 0.0, 1e-3);
    xmin = std::min(xmin, w.x()), xmax = std::max(xmax, w.x());
    ymin = std::min(ymin, w.y()), ymax = std::max(ymax, w.y());
  }
  // Corner rays: pixel centres (0, 0) and (W-1, H-1) are (W-1)/2 and (H-1)/2
  // pixels off axis: tan(43.5°)·31.5/32 and tan(29°)·23.5/24 at 1 m.
  const double hx = std::tan(43.5 * kDeg) * 31.5 / 32.0, hy = std::tan(29.0 * kDeg) * 23.5 / 24.0;
  EXPECT_NEAR(xmax, hx, 2e-3);
  EXPECT_NEAR(xmin, -hx, 2e-3);
  EXPECT_NEAR(ymax, hy, 2e-3);
  EXPECT_NEAR(ymin, -hy, 2e-3);
  // Row-major from the top-left: image x is world +x, image y (down) is world -y.
  const Eigen::Vector3d first = T * pts.front().cast<double>(), last = T * pts.back().cast<double>();
  EXPECT_NEAR(first.x(), -hx, 2e-3);
  EXPECT_NEAR(first.y(), hy, 2e-3);
  EXPECT_NEAR(last.x(), hx, 2e-3);
  EXPECT_NEAR(last.y(), -hy, 2e-3);
}

// Compares back-projected world heights with heightAt, skipping points within
// 1 cm (horizontally) of a discontinuity. Returns the number of points checked.
static int checkAgainstHeightAt(const TerrainModel& model, DepthCamera& cam, const Eigen::Isometry3d& T,
                                double* zmin, double* zmax) {
  std::vector<float> depth;
  cam.render(T, depth);
  std::vector<Eigen::Vector3f> pts;
  cam.pointCloud(depth, pts);
  int checked = 0;
  *zmin = 1e9, *zmax = -1e9;
  for (const Eigen::Vector3f& p : pts) {
    const Eigen::Vector3d w = T * p.cast<double>();
    const double h = model.heightAt(w.x(), w.y());
    bool edge = false;
    for (const auto& [dx, dy] : {std::pair{0.01, 0.0}, {-0.01, 0.0}, {0.0, 0.01}, {0.0, -0.01}})
      edge |= std::fabs(model.heightAt(w.x() + dx, w.y() + dy) - h) > 0.006;
    if (edge) continue;
    EXPECT_NEAR(w.z(), h, 5e-3) << "at (" << w.x() << ", " << w.y() << ")";
    *zmin = std::min(*zmin, w.z()), *zmax = std::max(*zmax, w.z());
    ++checked;
  }
  return checked;
}

// 2. A trunk-like camera (0.5 m up, 30° down) over a ramp and over a step.
TEST(DepthCamera, TiltedCameraSeesTheSimulatedTerrain) {
  const TerrainFeature ramp = fixtures::ramp(15.0);
  TerrainFeature step = fixtures::box({0.5, 0.0, 0.05}, {2.0, 3.0, 0.1});
  step.yaw_deg = 10.0;

  CameraIntrinsics off_centre;  // a principal point off the image centre
  off_centre.cx = 28.0;
  off_centre.cy = 26.0;
  for (const CameraIntrinsics& k : {CameraIntrinsics{}, off_centre}) {
    {
      const Terrain t = terrainOf({plane(0.0), ramp});
      const TerrainModel model(t);
      DepthCamera cam(terrainMesh(model), k, DepthNoise{}, 1);
      double zmin, zmax;
      const int n = checkAgainstHeightAt(model, cam, tilted({-1.0, 0.0, 0.5}, 30.0), &zmin, &zmax);
      EXPECT_GT(n, 1500);
      EXPECT_NEAR(zmin, 0.0, 5e-3);  // ground in front of the ramp
      EXPECT_GT(zmax, 0.3);          // and well up the 15° slope
    }
    {
      const Terrain t = terrainOf({plane(0.0), step});
      const TerrainModel model(t);
      DepthCamera cam(terrainMesh(model), k, DepthNoise{}, 1);
      double zmin, zmax;
      const int n = checkAgainstHeightAt(model, cam, tilted({-1.2, 0.1, 0.5}, 30.0), &zmin, &zmax);
      EXPECT_GT(n, 1500);
      EXPECT_NEAR(zmin, 0.0, 5e-3);  // the ground before the step
      EXPECT_NEAR(zmax, 0.1, 5e-3);  // and its top
    }
  }
}

// A heightfield whose samples lie on a tilted plane: the triangulation and
// heightAt's bilinear interpolation then agree everywhere.
TEST(DepthCamera, PlanarHeightfield) {
  TerrainFeature hf;
  hf.type = TerrainFeature::Type::Heightfield;
  hf.hf_origin = {-1.0, -3.0};
  hf.resolution = 0.1;
  hf.rows = 61;
  hf.cols = 61;
  for (int r = 0; r < hf.rows; ++r)
    for (int c = 0; c < hf.cols; ++c) hf.heights.push_back(0.05 * (c * hf.resolution) + 0.02 * (r * hf.resolution));
  const Terrain t = terrainOf({plane(-1.0), hf});
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{}, 1);
  double zmin, zmax;
  const int n = checkAgainstHeightAt(model, cam, tilted({-0.9, 0.0, 0.6}, 35.0), &zmin, &zmax);
  EXPECT_GT(n, 1500);
  EXPECT_GT(zmax - zmin, 0.1);
}

// 3. Pointing at the sky.
TEST(DepthCamera, SkyIsNoReturn) {
  const Terrain t = terrainOf({plane(0.0)});
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{0.01, 0.1}, 3);
  std::vector<float> depth;
  cam.render(cameraPose({0, 0, 1.0}, {0, 0, 1}, {1, 0, 0}), depth);
  ASSERT_EQ(depth.size(), 64u * 48u);
  EXPECT_EQ(countFinite(depth), 0u);
  std::vector<Eigen::Vector3f> pts(5);
  cam.pointCloud(depth, pts);
  EXPECT_TRUE(pts.empty());
  // An empty world too.
  DepthCamera empty(TriangleMesh{}, CameraIntrinsics{}, DepthNoise{}, 3);
  empty.render(lookingDown(1.0), depth);
  EXPECT_EQ(countFinite(depth), 0u);
}

// 4. Noise statistics, determinism and the generator's snapshot.
TEST(DepthCamera, NoiseStatisticsAndDeterminism) {
  const Terrain t = terrainOf({plane(0.0)});
  const TerrainModel model(t);
  const TriangleMesh mesh = terrainMesh(model);
  const DepthNoise noise{0.01, 0.1};
  const Eigen::Isometry3d T = tilted({0, 0, 0.5}, 30.0);  // depths from ~0.6 m to the 5 m far plane

  DepthCamera truth_cam(mesh, CameraIntrinsics{}, DepthNoise{}, 0);
  std::vector<float> truth;
  truth_cam.render(T, truth);
  const std::size_t valid = countFinite(truth);
  ASSERT_GT(valid, 1000u);

  DepthCamera cam(mesh, CameraIntrinsics{}, noise, 42);
  // Normalised error statistics overall and in three depth bands, so σ's
  // growth with z² (not z) is checked too.
  const double band_edges[4] = {0.0, 1.0, 2.0, 10.0};
  double sum = 0, sum2 = 0, bsum[3] = {0, 0, 0}, bsum2[3] = {0, 0, 0};
  std::size_t n = 0, dropped = 0, total = 0, bn[3] = {0, 0, 0};
  std::vector<float> img;
  for (int frame = 0; frame < 30; ++frame) {
    cam.render(T, img);
    for (std::size_t i = 0; i < img.size(); ++i) {
      if (!std::isfinite(truth[i])) {
        ASSERT_FALSE(std::isfinite(img[i]));
        continue;
      }
      ++total;
      if (!std::isfinite(img[i])) {
        ++dropped;
        continue;
      }
      const double z = truth[i];
      const double e = (img[i] - z) / (noise.stddev_per_m2 * z * z);  // normalised error
      sum += e, sum2 += e * e, ++n;
      for (int b = 0; b < 3; ++b)
        if (z >= band_edges[b] && z < band_edges[b + 1]) bsum[b] += e, bsum2[b] += e * e, ++bn[b];
    }
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(stddev, 1.0, 0.2);
  for (int b = 0; b < 3; ++b) {
    ASSERT_GT(bn[b], 5000u) << "band " << b;
    const double m = bsum[b] / bn[b];
    EXPECT_NEAR(m, 0.0, 0.05) << "band " << b;
    EXPECT_NEAR(std::sqrt(bsum2[b] / bn[b] - m * m), 1.0, 0.2) << "band " << b;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / total, noise.dropout, 0.03);

  // Same seed: bit-identical images; another seed: a different one.
  DepthCamera a(mesh, CameraIntrinsics{}, noise, 7), b(mesh, CameraIntrinsics{}, noise, 7),
      c(mesh, CameraIntrinsics{}, noise, 8);
  std::vector<float> ia, ib, ic;
  for (int frame = 0; frame < 3; ++frame) {
    a.render(T, ia);
    b.render(T, ib);
    c.render(T, ic);
    EXPECT_TRUE(bitIdentical(ia, ib)) << "frame " << frame;
    EXPECT_FALSE(bitIdentical(ia, ic)) << "frame " << frame;
  }

  // Save / load continues the stream exactly.
  ArchiveWriter w;
  w(a);
  std::vector<float> next_a;
  a.render(T, next_a);
  DepthCamera restored(mesh, CameraIntrinsics{}, noise, 12345);
  ArchiveReader r(w.bytes());
  r(restored);
  EXPECT_TRUE(r.atEnd());
  std::vector<float> next_restored;
  restored.render(T, next_restored);
  EXPECT_TRUE(bitIdentical(next_a, next_restored));
  c.render(T, ic);
  EXPECT_FALSE(bitIdentical(next_a, ic));
}

// Rendering stays on the calling thread (LP_NUM_THREADS=0 and
// MESA_SHADER_CACHE_DISABLE=true are set before the first context): the
// process has exactly one thread after rendering.
TEST(DepthCamera, RendersSingleThreaded) {
  const Terrain t = terrainOf({plane(0.0)});
  const TerrainModel model(t);
  DepthCamera cam(terrainMesh(model), CameraIntrinsics{}, DepthNoise{}, 1);
  std::vector<float> depth;
  cam.render(lookingDown(1.0), depth);
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
  ASSERT_NE(std::getenv("MESA_SHADER_CACHE_DISABLE"), nullptr);
  std::size_t threads = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task")) (void)e, ++threads;
  EXPECT_EQ(threads, 1u);
}

// 5. Two cameras alive at once, renders interleaved.
TEST(DepthCamera, TwoCamerasInterleaved) {
  const Terrain t1 = terrainOf({plane(0.0)});
  const TerrainModel m1(t1);
  const Terrain t2 = terrainOf({plane(0.3), box({0.0, 0.0, 0.4}, {0.5, 0.5, 0.2})});
  const TerrainModel m2(t2);
  CameraIntrinsics small;
  small.width = 40;
  small.height = 30;
  small.fx = small.fy = 30.0;
  small.cx = 19.5;
  small.cy = 14.5;
  auto a = std::make_unique<DepthCamera>(terrainMesh(m1), CameraIntrinsics{}, DepthNoise{}, 1);
  auto b = std::make_unique<DepthCamera>(terrainMesh(m2), small, DepthNoise{}, 2);
  std::vector<float> a1, b1, a2, b2;
  a->render(lookingDown(1.0), a1);
  b->render(lookingDown(2.0), b1);
  a->render(lookingDown(1.0), a2);
  b->render(lookingDown(2.0), b2);
  ASSERT_EQ(a1.size(), 64u * 48u);
  ASSERT_EQ(b1.size(), 40u * 30u);
  EXPECT_TRUE(bitIdentical(a1, a2));
  EXPECT_TRUE(bitIdentical(b1, b2));
  for (float z : a1) ASSERT_NEAR(z, 1.0, 1e-3);
  // b: the box top (z = 0.5) in the middle at 1.5 m, the raised plane (0.3) at 1.7 m.
  int on_box = 0, on_ground = 0;
  for (float z : b1) {
    if (std::fabs(z - 1.5) < 1e-3) ++on_box;
    else if (std::fabs(z - 1.7) < 1e-3) ++on_ground;
  }
  EXPECT_EQ(on_box + on_ground, 40 * 30);
  // The 0.5 m box at 1.5 m spans 0.5 / 1.5 · 30 = 10 px each way: ~100 pixels.
  EXPECT_NEAR(on_box, 100, 12);
  EXPECT_NEAR(b1[15 * 40 + 20], 1.5, 1e-3);
  EXPECT_NEAR(b1[0], 1.7, 1e-3);
  // Destroying one leaves the other working.
  a.reset();
  b->render(lookingDown(2.0), b2);
  EXPECT_TRUE(bitIdentical(b1, b2));
}
