#pragma once
// The geometry of every perception layer (and of the terrain the MPC sees): a square size x size grid,
// row-major (index row·size + col), row = y, col = x, cell side `resolution`,
// `origin` = world (x, y) of the centre of cell (size/2, size/2)
// (ElevationMapState::origin). The centre of cell (row, col) is
//   origin + ((col − size/2)·res, (row − size/2)·res).
#include <Eigen/Core>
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

}  // namespace terrace
