#include "cli/grid_export.hpp"

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <vector>

#include "cli/commands.hpp"
#include "engine/msgs/foxglove/Grid.pb.h"
#include "logs/grid_layer.hpp"
#include "report/png.hpp"
#include "run/run.hpp"

namespace terrace {
namespace {

int fail(const std::string& what, int code) {
  std::cerr << "terrace export: " << what << "\n";
  return code;
}

}  // namespace

int exportGridLayer(const LogFile& log, const LogChannel& ch, const GridExportOptions& o) {
  if (ch.schema_name != "foxglove.Grid")
    return fail(ch.topic + " is a " + ch.schema_name + " channel; --layer needs a foxglove.Grid channel", kExitBadInput);
  if (o.format != "csv" && o.format != "png") return fail("--layer writes --format csv or png", kExitBadInput);
  if (o.format == "png" && o.output.empty()) return fail("--format png needs --output FILE", kExitBadInput);
  const LogMessage* pick = nullptr;
  for (const LogMessage& m : log.messages()) {
    if (m.channel != ch.id) continue;
    if (o.time_s && static_cast<double>(m.log_time) > *o.time_s * 1e9) break;
    pick = &m;
  }
  if (!pick) return fail(ch.topic + " has no message" + (o.time_s ? " at or before the --time given" : ""), kExitBadInput);
  foxglove::Grid g;
  if (!g.ParseFromString(pick->data))
    return fail("cannot decode " + ch.topic + " message " + std::to_string(pick->sequence), kExitBadLog);
  const std::string where = ch.topic + " message " + std::to_string(pick->sequence);
  GridLayer layer;
  std::string why;
  if (!readGridLayer(g, o.layer, layer, why)) {
    const bool absent = why.rfind("no layer", 0) == 0;
    return fail((absent ? ch.topic + " has " : where + ": ") + why, absent ? kExitBadInput : kExitBadLog);
  }
  const std::size_t rows = layer.rows, cols = layer.cols;
  const std::vector<double>& v = layer.values;

  if (o.format == "csv") {
    std::ofstream file;
    if (!o.output.empty()) {
      file.open(o.output, std::ios::trunc);
      if (!file) return fail("cannot write " + o.output, kExitBadInput);
    }
    std::ostream& os = o.output.empty() ? std::cout : file;
    char head[512];
    std::snprintf(head, sizeof head,
                  "# layer=%s channel=%s log_time_ns=%lld rows=%llu cols=%llu cell_x=%.17g cell_y=%.17g corner_x=%.17g "
                  "corner_y=%.17g (row 0 = lowest y, column 0 = lowest x)\n",
                  o.layer.c_str(), ch.topic.c_str(), static_cast<long long>(pick->log_time), static_cast<unsigned long long>(rows),
                  static_cast<unsigned long long>(cols), layer.cell_x, layer.cell_y, layer.corner_x, layer.corner_y);
    os << head;
    char cell[32];
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols; ++c) {
        const double x = v[r * cols + c];
        if (std::isnan(x)) std::snprintf(cell, sizeof cell, "nan");
        else std::snprintf(cell, sizeof cell, "%.9g", x);
        os << (c ? "," : "") << cell;
      }
      os << "\n";
    }
    return os ? kExitOk : fail("write failed: " + o.output, kExitBadInput);
  }

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  // Viridis, NaN black, +y up, 4 × 4 pixels a cell; PNG by report/png (zlib, no image library to load).
  constexpr int kScale = 4;
  RgbImage image(static_cast<int>(cols) * kScale, static_cast<int>(rows) * kScale);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const double x = v[r * cols + c];
      const Rgb colour = !std::isfinite(x) ? Rgb{} : viridis(hi <= lo ? 0.0 : (x - lo) / (hi - lo));
      const int top = static_cast<int>(rows - 1 - r) * kScale;
      for (int dy = 0; dy < kScale; ++dy)
        for (int dx = 0; dx < kScale; ++dx) image.at(static_cast<int>(c) * kScale + dx, top + dy) = colour;
    }
  try {
    writeFileAtomically(o.output, encodePng(image));
  } catch (const std::exception& e) {
    return fail("cannot write " + o.output + ": " + e.what(), kExitBadInput);
  }
  if (std::isfinite(lo))
    std::printf("%s: layer %s at %.3f s, %llu x %llu cells, colour range %.6g .. %.6g (NaN black)\n", o.output.c_str(),
                o.layer.c_str(), static_cast<double>(pick->log_time) * 1e-9, static_cast<unsigned long long>(cols),
                static_cast<unsigned long long>(rows), lo, hi);
  else
    std::printf("%s: layer %s at %.3f s has no finite value (all black)\n", o.output.c_str(), o.layer.c_str(),
                static_cast<double>(pick->log_time) * 1e-9);
  return kExitOk;
}

}  // namespace terrace
