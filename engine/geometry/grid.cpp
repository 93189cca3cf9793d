#include "engine/geometry/grid.hpp"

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

}  // namespace terrace
