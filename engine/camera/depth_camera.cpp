#include "engine/camera/depth_camera.hpp"

#include "engine/camera/osmesa.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace terrace {

struct DepthCamera::Gl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> colour;  // the context's RGBA colour buffer
  std::vector<float> raw;             // depth buffer read-back, bottom row first
};

CameraIntrinsics CameraIntrinsics::fromFov(int width, int height, double hfov_deg, double vfov_deg, double near,
                                           double far) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  k.fy = 0.5 * height / std::tan(0.5 * vfov_deg * M_PI / 180.0);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  k.near = near;
  k.far = far;
  return k;
}

DepthCamera::DepthCamera(const TriangleMesh& world, const CameraIntrinsics& k, const DepthNoise& noise,
                         std::uint64_t seed)
    : k_(k), noise_(noise), rng_(seed), gl_(std::make_unique<Gl>()) {
  if (k_.width <= 0 || k_.height <= 0 || !(k_.near > 0) || !(k_.far > k_.near) || !(k_.fx > 0) || !(k_.fy > 0))
    throw std::invalid_argument("DepthCamera: bad intrinsics");
  vertices_.reserve(world.vertices.size() * 3);
  for (const Eigen::Vector3f& v : world.vertices) vertices_.insert(vertices_.end(), {v.x(), v.y(), v.z()});
  indices_.reserve(world.triangles.size() * 3);
  for (const Eigen::Vector3i& t : world.triangles)
    for (int i = 0; i < 3; ++i) {
      if (t[i] < 0 || static_cast<std::size_t>(t[i]) >= world.vertices.size())
        throw std::invalid_argument("DepthCamera: triangle index out of range");
      indices_.push_back(static_cast<unsigned int>(t[i]));
    }

  forceSingleThreadedMesa();
  const OsMesaApi& gl = osmesa();
  gl_->ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!gl_->ctx) throw std::runtime_error("DepthCamera: OSMesaCreateContextExt failed");
  gl_->colour.assign(static_cast<std::size_t>(k_.width) * k_.height * 4, 0);
  gl_->raw.assign(static_cast<std::size_t>(k_.width) * k_.height, 1.0f);
  if (loadedMesa().empty()) {
    if (!gl.OSMesaMakeCurrent(gl_->ctx, gl_->colour.data(), GL_UNSIGNED_BYTE, k_.width, k_.height))
      throw std::runtime_error("DepthCamera: OSMesaMakeCurrent failed");
    const auto str = [&](GLenum name) {
      const GLubyte* s = gl.glGetString(name);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    loadedMesa() = str(GL_VERSION) + "; " + str(GL_RENDERER);
  }
}

std::string loadedMesaVersion() { return loadedMesa(); }

DepthCamera::~DepthCamera() {
  if (gl_ && gl_->ctx) osmesa().OSMesaDestroyContext(gl_->ctx);
}

void DepthCamera::render(const Eigen::Isometry3d& world_T_camera, std::vector<float>& depth) {
  const int W = k_.width, H = k_.height;
  const OsMesaApi& gl = osmesa();
  if (!gl.OSMesaMakeCurrent(gl_->ctx, gl_->colour.data(), GL_UNSIGNED_BYTE, W, H))
    throw std::runtime_error("DepthCamera: OSMesaMakeCurrent failed");

  const double n = k_.near, f = k_.far;
  // Projection (column-major for GL). GL's eye frame is x right, y up, looking
  // along -z; the window origin is bottom-left and pixel centres sit at +0.5.
  // Chosen so that pixel (u, v) of the flipped image is the ray through image
  // coordinates (u, v) of the intrinsics.
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * k_.fx / W;
  P(0, 2) = 1.0 - 2.0 * (k_.cx + 0.5) / W;
  P(1, 1) = 2.0 * k_.fy / H;
  P(1, 2) = 2.0 * (k_.cy + 0.5) / H - 1.0;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  // Model-view: world -> optical camera frame -> GL eye frame (flip y and z).
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1.0;
  flip(2, 2) = -1.0;
  const Eigen::Matrix4d MV = flip * world_T_camera.inverse().matrix();

  gl.glDisable(GL_DITHER);
  const float clear[4] = {0, 0, 0, 0};
  beginFrame(gl, W, H, P.data(), MV.data(), clear);
  if (!indices_.empty()) {
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glVertexPointer(3, GL_FLOAT, 0, vertices_.data());
    gl.glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT, indices_.data());
    gl.glDisableClientState(GL_VERTEX_ARRAY);
  }
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, gl_->raw.data());
  gl.glFinish();
  if (const GLenum err = gl.glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("DepthCamera: GL error " + std::to_string(err));

  const float nan = std::numeric_limits<float>::quiet_NaN();
  depth.resize(static_cast<std::size_t>(W) * H);
  for (int v = 0; v < H; ++v) {
    const float* src = gl_->raw.data() + static_cast<std::size_t>(H - 1 - v) * W;  // GL rows are bottom-up
    float* dst = depth.data() + static_cast<std::size_t>(v) * W;
    for (int u = 0; u < W; ++u) {
      const double d = src[u];
      dst[u] = d >= 1.0 ? nan : static_cast<float>(n * f / (f - d * (f - n)));
    }
  }

  if (noise_.stddev_per_m2 > 0.0 || noise_.dropout > 0.0) {
    for (float& z : depth) {
      const double drop = rng_.uniform();
      const double g = rng_.normal();
      if (!std::isfinite(z)) continue;
      if (drop < noise_.dropout) {
        z = nan;
        continue;
      }
      const double zt = z;
      z = static_cast<float>(zt + noise_.stddev_per_m2 * zt * zt * g);
    }
  }
}

void depthPointCloud(const CameraIntrinsics& k, const std::vector<float>& depth, std::vector<Eigen::Vector3f>& points) {
  points.clear();
  const int W = k.width, H = k.height;
  if (depth.size() != static_cast<std::size_t>(W) * H) throw std::invalid_argument("depthPointCloud: image size");
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float z = depth[static_cast<std::size_t>(v) * W + u];
      if (!std::isfinite(z)) continue;
      points.emplace_back(static_cast<float>((u - k.cx) / k.fx * z), static_cast<float>((v - k.cy) / k.fy * z), z);
    }
}

}  // namespace terrace
