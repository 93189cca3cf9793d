#include "engine/geometry/grid.hpp"

#include <algorithm>
#include <cmath>

namespace terrace {

bool GridGeometry::cellOf(double x, double y, int& row, int& col) const {
  if (size <= 0 || !(resolution > 0.0)) return false;
  const double u = std::floor((x - origin.x()) / resolution + 0.5) + size / 2;
  const double v = std::floor((y - origin.y()) / resolution + 0.5) + size / 2;
  // The comparisons are false for NaN, so non-finite input lands here too.
  if (!(u >= 0.0 && u < size && v >= 0.0 && v < size)) return false;
  col = static_cast<int>(u);
  row = static_cast<int>(v);
  return true;
}

double GridGeometry::interpolate(const std::vector<float>& layer, double x, double y, Eigen::Vector2d* gradient) const {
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
