#pragma once
// `terrace export LOG --channel /perception/map --layer NAME --format csv|png`:
// one field of a foxglove.Grid message as a matrix (CSV) or an image (PNG).
#include <optional>
#include <string>

#include "logs/log_file.hpp"

namespace terrace {

struct GridExportOptions {
  std::string layer;
  std::string format;           // csv | png
  std::optional<double> time_s;  // the last message at or before it (default: the channel's last)
  std::string output;           // required for png; csv defaults to standard output
};

// Exit code (cli/commands.hpp). CSV: a '#' header line (layer, stamp, grid
// geometry), then one line per grid row from row 0 (lowest y) up, cells from
// the lowest x; NaN as "nan". PNG: 8-bit colour (OpenCV's viridis map) scaled
// from the layer's finite minimum to maximum, NaN black, north (+y) up, each
// cell 4 x 4 pixels; the range is printed.
int exportGridLayer(const LogFile& log, const LogChannel& channel, const GridExportOptions& o);

}  // namespace terrace
