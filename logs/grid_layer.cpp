#include "logs/grid_layer.hpp"

#include <cstring>

namespace terrace {
namespace {

using Field = foxglove::PackedElementField;

int fieldBytes(Field::NumericType t) {
  switch (t) {
    case Field::UINT8:
    case Field::INT8: return 1;
    case Field::UINT16:
    case Field::INT16: return 2;
    case Field::UINT32:
    case Field::INT32:
    case Field::FLOAT32: return 4;
    case Field::FLOAT64: return 8;
    default: return 0;
  }
}

template <class T>
double readAs(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

double readField(const char* p, Field::NumericType t) {
  switch (t) {
    case Field::UINT8: return readAs<std::uint8_t>(p);
    case Field::INT8: return readAs<std::int8_t>(p);
    case Field::UINT16: return readAs<std::uint16_t>(p);
    case Field::INT16: return readAs<std::int16_t>(p);
    case Field::UINT32: return readAs<std::uint32_t>(p);
    case Field::INT32: return readAs<std::int32_t>(p);
    case Field::FLOAT32: return readAs<float>(p);
    default: return readAs<double>(p);
  }
}

}  // namespace

std::string gridFieldNames(const foxglove::Grid& g) {
  std::string names;
  for (const Field& f : g.fields()) names += (names.empty() ? "" : " ") + f.name();
  return names;
}

bool readGridLayer(const foxglove::Grid& g, const std::string& name, GridLayer& out, std::string& why) {
  const Field* field = nullptr;
  for (const Field& f : g.fields())
    if (f.name() == name) field = &f;
  if (!field) {
    why = "no layer '" + name + "'; it has: " + gridFieldNames(g);
    return false;
  }
  const std::uint64_t cols = g.column_count(), stride = g.cell_stride(), row_stride = g.row_stride();
  const int bytes = fieldBytes(field->type());
  if (cols == 0 || bytes == 0 || field->offset() + bytes > stride || row_stride < cols * stride || g.data().size() % row_stride != 0) {
    why = "inconsistent grid (column_count, strides, field '" + name + "' or data size)";
    return false;
  }
  out.rows = g.data().size() / row_stride;
  out.cols = cols;
  out.cell_x = g.cell_size().x(), out.cell_y = g.cell_size().y();
  out.corner_x = g.pose().position().x(), out.corner_y = g.pose().position().y();
  out.values.resize(out.rows * cols);
  for (std::uint64_t r = 0; r < out.rows; ++r)
    for (std::uint64_t c = 0; c < cols; ++c)
      out.values[r * cols + c] = readField(g.data().data() + r * row_stride + c * stride + field->offset(), field->type());
  return true;
}

}  // namespace terrace
