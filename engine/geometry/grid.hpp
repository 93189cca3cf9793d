#pragma once
// The geometry of every perception layer (and of the terrain the MPC sees): a square size x size grid,
// row-major (index row·size + col), row = y, col = x, cell side `resolution`,
// `origin` = world (x, y) of the centre of cell (size/2, size/2)
// (ElevationMapState::origin). The centre of cell (row, col) is
//   origin + ((col − size/2)·res, (row − size/2)·res).
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <vector>

namespace terrace {

struct GridGeometry {
  int size = 0;
  double resolution = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();

  std::size_t cells() const { return size > 0 ? static_cast<std::size_t>(size) * static_cast<std::size_t>(size) : 0; }
  Eigen::Vector2d cellCenter(int row, int col) const {
    return origin + resolution * Eigen::Vector2d(col - size / 2, row - size / 2);
  }
  // Cell containing world (x, y); false outside the grid or for non-finite input.
  // Agrees with ElevationMap::cellOf except for rounding exactly on a cell edge.
  bool cellOf(double x, double y, int& row, int& col) const;

  // Bilinear interpolation of a row-major layer between cell centres at world
  // (x, y) and, if `gradient` is given, the gradient (d/dx, d/dy) of that
  // bilinear patch (per metre). The point is clamped to the rectangle spanned
  // by the border cell centres (NaN clamps to the low border), so no read is
  // outside the grid; outside, the gradient is the border patch's at the
  // clamped point (not zero). Finite whenever the four values read are finite;
  // an empty grid (or a layer of the wrong size) returns 0 and a zero gradient.
  double interpolate(const std::vector<float>& layer, double x, double y, Eigen::Vector2d* gradient = nullptr) const;
};

// Inline: the region growing of the foothold polygons calls it for every edge sample.
inline double GridGeometry::interpolate(const std::vector<float>& layer, double x, double y, Eigen::Vector2d* gradient) const {
  if (gradient) gradient->setZero();
  if (size <= 0 || layer.size() != cells() || !(resolution > 0.0)) return 0.0;
  const double hi = size - 1;
  double u = (x - origin.x()) / resolution + size / 2;  // continuous col
  double v = (y - origin.y()) / resolution + size / 2;  // continuous row
  if (!(u >= 0.0)) u = 0.0;  // also catches NaN
  if (!(u <= hi)) u = hi;
  if (!(v >= 0.0)) v = 0.0;
  if (!(v <= hi)) v = hi;
  if (size == 1) return layer[0];
  const int c0 = std::min(static_cast<int>(u), size - 2), r0 = std::min(static_cast<int>(v), size - 2);
  const double s = u - c0, t = v - r0;
  auto at = [&](int r, int c) { return static_cast<double>(layer[static_cast<std::size_t>(r) * size + c]); };
  const double v00 = at(r0, c0), v01 = at(r0, c0 + 1), v10 = at(r0 + 1, c0), v11 = at(r0 + 1, c0 + 1);
  if (gradient) {
    gradient->x() = ((v01 - v00) * (1.0 - t) + (v11 - v10) * t) / resolution;
    gradient->y() = ((v10 - v00) * (1.0 - s) + (v11 - v01) * s) / resolution;
  }
  return (v00 * (1.0 - s) + v01 * s) * (1.0 - t) + (v10 * (1.0 - s) + v11 * s) * t;
}

}  // namespace terrace
