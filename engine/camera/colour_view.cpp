#include "engine/camera/colour_view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/camera/osmesa.hpp"

namespace terrace {

void ColouredMesh::add(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Rgb8& colour) {
  const int i = static_cast<int>(vertices.size());
  vertices.push_back(a), vertices.push_back(b), vertices.push_back(c);
  triangles.emplace_back(i, i + 1, i + 2);
  colours.push_back(colour);
}

std::vector<Rgb8> renderColourView(const ColouredMesh& mesh, const ViewPose& view, int W, int H) {
  if (W <= 0 || H <= 0) throw std::invalid_argument("renderColourView: bad image size");
  forceSingleThreadedMesa();
  const OsMesaApi& gl = osmesa();
  OSMesaContext ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("renderColourView: OSMesaCreateContextExt failed");
  std::vector<unsigned char> buffer(static_cast<std::size_t>(W) * H * 4, 0);
  struct Release {
    const OsMesaApi& gl;
    OSMesaContext ctx;
    ~Release() { gl.OSMesaDestroyContext(ctx); }
  } release{gl, ctx};
  if (!gl.OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, W, H))
    throw std::runtime_error("renderColourView: OSMesaMakeCurrent failed");

  // Look-at model-view and a perspective projection (column-major for GL).
  const Eigen::Vector3d fwd = (view.target - view.eye).normalized();
  const Eigen::Vector3d right = fwd.cross(view.up).normalized();
  const Eigen::Vector3d up = right.cross(fwd);
  Eigen::Matrix4d MV = Eigen::Matrix4d::Identity();
  MV.block<1, 3>(0, 0) = right.transpose();
  MV.block<1, 3>(1, 0) = up.transpose();
  MV.block<1, 3>(2, 0) = -fwd.transpose();
  MV.block<3, 1>(0, 3) = -MV.block<3, 3>(0, 0) * view.eye;
  const double n = view.near, f = view.far, ty = 1.0 / std::tan(0.5 * view.vfov_deg * M_PI / 180.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = ty * H / W;
  P(1, 1) = ty;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;

  // Flat shading on the CPU: one colour per triangle, vertices unshared.
  const Eigen::Vector3d light = (-fwd + 1.6 * Eigen::Vector3d::UnitZ() + 0.4 * right).normalized();
  std::vector<float> xyz;
  std::vector<unsigned char> rgb;
  xyz.reserve(mesh.triangles.size() * 9);
  rgb.reserve(mesh.triangles.size() * 9);
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const Eigen::Vector3i& t = mesh.triangles[k];
    for (int i = 0; i < 3; ++i)
      if (t[i] < 0 || static_cast<std::size_t>(t[i]) >= mesh.vertices.size())
        throw std::invalid_argument("renderColourView: triangle index out of range");
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    if (nrm.norm() < 1e-12) continue;
    nrm.normalize();
    if (nrm.dot(view.eye - a) < 0) nrm = -nrm;  // the side the eye sees
    const double shade = 0.38 + 0.62 * std::max(0.0, nrm.dot(light));
    const Rgb8& col = k < mesh.colours.size() ? mesh.colours[k] : Rgb8{180, 180, 180};
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3f& v = mesh.vertices[t[i]];
      xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
      for (int ch = 0; ch < 3; ++ch) rgb.push_back(static_cast<unsigned char>(std::min(255.0, col[ch] * shade)));
    }
  }

  gl.glShadeModel(GL_FLAT);
  const float sky[4] = {0.86f, 0.91f, 0.96f, 1.0f};
  beginFrame(gl, W, H, P.data(), MV.data(), sky);
  if (!xyz.empty()) {
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glEnableClientState(GL_COLOR_ARRAY);
    gl.glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    gl.glColorPointer(3, GL_UNSIGNED_BYTE, 0, rgb.data());
    gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyz.size() / 3));
    gl.glDisableClientState(GL_COLOR_ARRAY);
    gl.glDisableClientState(GL_VERTEX_ARRAY);
  }
  gl.glFinish();
  if (const GLenum err = gl.glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("renderColourView: GL error " + std::to_string(err));
  std::vector<Rgb8> out(static_cast<std::size_t>(W) * H);
  for (int y = 0; y < H; ++y)  // GL rows are bottom-up
    for (int x = 0; x < W; ++x) {
      const unsigned char* p = &buffer[(static_cast<std::size_t>(H - 1 - y) * W + x) * 4];
      out[static_cast<std::size_t>(y) * W + x] = {p[0], p[1], p[2]};
    }
  return out;
}

}  // namespace terrace
