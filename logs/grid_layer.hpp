#pragma once
// One field of a foxglove.Grid message as a matrix of doubles: what `terrace
// export --layer` writes and what a report draws under the footholds.
#include <string>
#include <vector>

#include "engine/msgs/foxglove/Grid.pb.h"

namespace terrace {

struct GridLayer {
  std::size_t rows = 0, cols = 0;     // row 0 = lowest y, column 0 = lowest x
  double cell_x = 0.0, cell_y = 0.0;  // [m]
  double corner_x = 0.0, corner_y = 0.0;  // world x, y of cell (0, 0)'s corner
  std::vector<double> values;          // rows * cols, row-major, NaN = no value
  double at(std::size_t r, std::size_t c) const { return values[r * cols + c]; }
};

// The grid's field names, space-separated.
std::string gridFieldNames(const foxglove::Grid& g);
// False with `why` when the grid has no such field or its geometry is inconsistent
// (column count, strides, the field's offset or the data size).
bool readGridLayer(const foxglove::Grid& g, const std::string& name, GridLayer& out, std::string& why);

}  // namespace terrace
