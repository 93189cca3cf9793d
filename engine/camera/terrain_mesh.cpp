#include "engine/camera/terrain_mesh.hpp"

namespace terrace {
namespace {

int addVertex(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p.cast<float>());
  return static_cast<int>(m.vertices.size()) - 1;
}

void addPlane(TriangleMesh& m, double h) {
  const double e = kTerrainPlaneHalfExtent;
  const int a = addVertex(m, {-e, -e, h}), b = addVertex(m, {e, -e, h}), c = addVertex(m, {e, e, h}),
            d = addVertex(m, {-e, e, h});
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
}

void addBox(TriangleMesh& m, const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  // Corner i has local coordinates (±x, ±y, ±z) from bits 0, 1, 2 of i.
  int v[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                (i & 4 ? 0.5 : -0.5) * size.z());
    v[i] = addVertex(m, pose * local);
  }
  // Each face as a quad, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
  for (const auto& f : faces) {
    m.triangles.emplace_back(v[f[0]], v[f[1]], v[f[2]]);
    m.triangles.emplace_back(v[f[0]], v[f[2]], v[f[3]]);
  }
}

void addHeightfield(TriangleMesh& m, const TerrainFeature& f) {
  if (f.rows < 2 || f.cols < 2) return;
  const int base = static_cast<int>(m.vertices.size());
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c)
      addVertex(m, {f.hf_origin[0] + c * f.resolution, f.hf_origin[1] + r * f.resolution,
                    f.heights[static_cast<std::size_t>(r) * f.cols + c]});
  const auto V = [&](int r, int c) { return base + r * f.cols + c; };
  for (int r = 0; r + 1 < f.rows; ++r)
    for (int c = 0; c + 1 < f.cols; ++c) {
      m.triangles.emplace_back(V(r, c), V(r, c + 1), V(r + 1, c));
      m.triangles.emplace_back(V(r + 1, c + 1), V(r + 1, c), V(r, c + 1));
    }
}

}  // namespace

TriangleMesh terrainMesh(const TerrainModel& terrain) {
  TriangleMesh m;
  for (const TerrainPrimitive& p : terrain.primitives()) {
    switch (p.type) {
      case TerrainFeature::Type::Plane: addPlane(m, p.plane_height); break;
      case TerrainFeature::Type::Box:
      case TerrainFeature::Type::Ramp: addBox(m, p.pose, p.size); break;
      case TerrainFeature::Type::Heightfield: addHeightfield(m, *p.feature); break;
    }
  }
  return m;
}

void appendMesh(TriangleMesh& a, const TriangleMesh& b) {
  const int off = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Eigen::Vector3i& t : b.triangles) a.triangles.push_back(t + Eigen::Vector3i::Constant(off));
}

}  // namespace terrace
