#include "engine/perception/elevation_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/core/archive.hpp"

namespace terrace {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kGateSigma = 3.0;
constexpr double kWellInsideGate2 = 0.99 * kGateSigma * kGateSigma;

// The per-cell float layers, in a fixed order (recentring and snapshots treat them alike).
template <class State>  // ElevationMapState, const or not
auto floatLayers(State& s) {
  return std::array{&s.height, &s.variance, &s.offset_x, &s.offset_y};
}

// floor(q) for |q| ≤ 4e18: the truncation, one less below a negative non-integer (baseline
// x86-64 has no rounding instruction, so std::floor is a dozen, and fuse() takes two per point).
std::int64_t floorToInt(double q) {
  const std::int64_t t = static_cast<std::int64_t>(q);
  return t - (q < static_cast<double>(t));
}

// Global lattice index (floor(x / res), floor(y / res)) of the cell containing
// (x, y); false for non-finite input or beyond ±4e18 (where int64 would not hold it).
// The bound on x / res is the bound on its floor: doubles that large are integers.
bool latticeIndex(double x, double y, double res, std::int64_t& ix, std::int64_t& iy) {
  const double u = x / res, v = y / res;
  if (!(std::fabs(u) <= 4e18) || !(std::fabs(v) <= 4e18)) return false;  // also NaN and ±inf
  ix = floorToInt(u);
  iy = floorToInt(v);
  return true;
}
}  // namespace

ElevationMap::ElevationMap(const ElevationMapConfig& c) : c_(c) {
  if (c_.size <= 0 || !(c_.resolution > 0)) throw std::invalid_argument("ElevationMap: size and resolution must be > 0");
  const std::size_t n = static_cast<std::size_t>(c_.size) * static_cast<std::size_t>(c_.size);
  for (std::vector<float>* layer : floatLayers(s_)) layer->assign(n, kNaN);
  s_.update_time.assign(n, -1);
  s_.center_ix = s_.center_iy = 0;
  s_.origin = Eigen::Vector2d(0.5 * c_.resolution, 0.5 * c_.resolution);
}

bool ElevationMap::cellOf(double x, double y, int& row, int& col) const {
  std::int64_t ix, iy;
  return latticeIndex(x, y, c_.resolution, ix, iy) && localCell(ix, iy, row, col);
}

bool ElevationMap::localCell(std::int64_t ix, std::int64_t iy, int& row, int& col) const {
  const std::int64_t lc = ix - s_.center_ix + c_.size / 2;
  const std::int64_t lr = iy - s_.center_iy + c_.size / 2;
  if (lc < 0 || lr < 0 || lc >= c_.size || lr >= c_.size) return false;
  row = static_cast<int>(lr);
  col = static_cast<int>(lc);
  return true;
}

Eigen::Vector2d ElevationMap::cellCenter(int row, int col) const {
  return Eigen::Vector2d((static_cast<double>(s_.center_ix + col - c_.size / 2) + 0.5) * c_.resolution,
                         (static_cast<double>(s_.center_iy + row - c_.size / 2) + 0.5) * c_.resolution);
}

void ElevationMap::recenter(double x, double y) {
  std::int64_t nix, niy;
  if (!latticeIndex(x, y, c_.resolution, nix, niy)) return;
  const std::int64_t dx = nix - s_.center_ix, dy = niy - s_.center_iy;
  if (dx == 0 && dy == 0) return;
  const int n = c_.size;
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  // New local (r, c) holds old local (r + dy, c + dx); cells from outside are unobserved.
  auto shifted = [&](const auto& old, auto fill) {
    std::vector<decltype(fill)> out(cells, fill);
    if (std::llabs(dx) >= n || std::llabs(dy) >= n) return out;
    for (int r = 0; r < n; ++r) {
      const std::int64_t orow = r + dy;
      if (orow < 0 || orow >= n) continue;
      for (int c = 0; c < n; ++c) {
        const std::int64_t ocol = c + dx;
        if (ocol < 0 || ocol >= n) continue;
        out[static_cast<std::size_t>(r) * n + c] = old[static_cast<std::size_t>(orow) * n + static_cast<std::size_t>(ocol)];
      }
    }
    return out;
  };
  for (std::vector<float>* layer : floatLayers(s_)) *layer = shifted(*layer, kNaN);
  s_.update_time = shifted(s_.update_time, std::int64_t{-1});
  s_.center_ix = nix;
  s_.center_iy = niy;
  s_.origin = Eigen::Vector2d((static_cast<double>(nix) + 0.5) * c_.resolution,
                              (static_cast<double>(niy) + 0.5) * c_.resolution);
}

int ElevationMap::fuse(Time t, const Eigen::Isometry3d& world_T_camera,
                       const std::vector<Eigen::Vector3f>& points_camera, FuseCounts* counts) {
  const Eigen::Matrix3d R = world_T_camera.linear();
  const Eigen::Vector3d p0 = world_T_camera.translation();
  // localCell with its invariants hoisted (the int64 stores into update_time could alias center_ix,
  // so they would be reloaded per point): local col = ix − ix0, row = iy − iy0, both in [0, size).
  const std::int64_t ix0 = s_.center_ix - c_.size / 2, iy0 = s_.center_iy - c_.size / 2;
  const std::uint64_t size = static_cast<std::uint64_t>(c_.size);
  FuseCounts k;
  for (const Eigen::Vector3f& pf : points_camera) {
    if (!std::isfinite(pf.x()) || !std::isfinite(pf.y()) || !std::isfinite(pf.z())) {
      ++k.invalid;
      continue;
    }
    const Eigen::Vector3d pc = pf.cast<double>();
    const Eigen::Vector3d pw = R * pc + p0;
    if (!pw.allFinite()) {
      ++k.invalid;
      continue;
    }
    std::int64_t ix, iy;
    if (!latticeIndex(pw.x(), pw.y(), c_.resolution, ix, iy)) {
      ++k.outside;
      continue;
    }
    const std::uint64_t col = static_cast<std::uint64_t>(ix - ix0), row = static_cast<std::uint64_t>(iy - iy0);
    if (col >= size || row >= size) {  // negative differences wrap to beyond size
      ++k.outside;
      continue;
    }
    const std::size_t i = row * size + col;
    // cellCenter(row, col) from the lattice index it comes from (center_ix + col − size/2 = ix).
    const Eigen::Vector2d off = pw.head<2>() - Eigen::Vector2d((static_cast<double>(ix) + 0.5) * c_.resolution,
                                                               (static_cast<double>(iy) + 0.5) * c_.resolution);
    const double z = pw.z();
    const double vp = std::clamp(c_.point_variance_per_m2 * pc.squaredNorm(), c_.min_variance, c_.max_variance);
    const float hf = s_.height[i];
    bool replace = std::isnan(hf);
    if (!replace) {
      const double h = hf, v = s_.variance[i];
      // Most points fall well inside the gate; d² < 0.99 gate² (with room for
      // rounding) decides that without the square root.
      const double d = z - h;
      const double gate = d * d < kWellInsideGate2 * (v + vp) ? std::numeric_limits<double>::infinity()
                                                              : kGateSigma * std::sqrt(v + vp);
      if (d < -gate || (d > gate && v < vp)) {  // outlier below, or above a confident cell
        ++k.rejected;
        continue;
      }
      replace = d > gate;  // far above a cell no more certain than the point: re-learn it
      if (!replace) {
        auto blend = [&](double cell, double point) { return static_cast<float>((vp * cell + v * point) / (v + vp)); };
        s_.height[i] = blend(h, z);
        s_.offset_x[i] = blend(s_.offset_x[i], off.x());
        s_.offset_y[i] = blend(s_.offset_y[i], off.y());
        s_.variance[i] = static_cast<float>(std::clamp(v * vp / (v + vp), c_.min_variance, c_.max_variance));
      }
    }
    if (replace) {
      s_.height[i] = static_cast<float>(z);
      s_.variance[i] = static_cast<float>(vp);
      s_.offset_x[i] = static_cast<float>(off.x());
      s_.offset_y[i] = static_cast<float>(off.y());
    }
    s_.update_time[i] = t;
    ++k.fused;
  }
  if (counts) *counts = k;
  return k.fused;
}

int ElevationMap::initialiseFootprint(Time t, const Eigen::Vector2d& centre, double yaw, double half_length,
                                      double half_width, double height, double variance) {
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-ax.y(), ax.x());
  const float h = static_cast<float>(height);
  const float var = static_cast<float>(std::clamp(variance, c_.min_variance, c_.max_variance));
  int set = 0;
  for (int row = 0; row < c_.size; ++row)
    for (int col = 0; col < c_.size; ++col) {
      const Eigen::Vector2d d = cellCenter(row, col) - centre;
      const std::size_t i = static_cast<std::size_t>(row) * c_.size + col;
      if (std::fabs(d.dot(ax)) > half_length || std::fabs(d.dot(ay)) > half_width || !std::isnan(s_.height[i])) continue;
      s_.height[i] = h;
      s_.variance[i] = var;
      s_.offset_x[i] = s_.offset_y[i] = 0.0f;
      s_.update_time[i] = t;
      ++set;
    }
  return set;
}

void ElevationMap::predict(Time t) {
  if (s_.stamp < 0) {
    s_.stamp = t;
    return;
  }
  if (t <= s_.stamp) return;
  const double add = c_.process_variance_per_s * toSeconds(t - s_.stamp);
  for (float& v : s_.variance)
    if (!std::isnan(v)) v = static_cast<float>(std::min(static_cast<double>(v) + add, c_.max_variance));
  s_.stamp = t;
}

double ElevationMap::heightAt(double x, double y) const {
  int r, c;
  if (!cellOf(x, y, r, c)) return std::numeric_limits<double>::quiet_NaN();
  return s_.height[static_cast<std::size_t>(r) * c_.size + c];
}

double ElevationMap::varianceAt(double x, double y) const {
  int r, c;
  if (!cellOf(x, y, r, c)) return std::numeric_limits<double>::quiet_NaN();
  return s_.variance[static_cast<std::size_t>(r) * c_.size + c];
}

template <class A, class S>
void ElevationMap::fields(A& a, S& map) {
  a.tag("elevation_map");
  std::uint64_t size = static_cast<std::uint64_t>(map.c_.size);
  double resolution = map.c_.resolution;
  a(size, resolution);
  if constexpr (A::kLoading) {
    if (size != static_cast<std::uint64_t>(map.c_.size)) throw ArchiveError("snapshot: elevation map size differs");
    if (resolution != map.c_.resolution) throw ArchiveError("snapshot: elevation map resolution differs");
    ElevationMapState s;
    a(s);
    const std::size_t n = static_cast<std::size_t>(map.c_.size) * map.c_.size;
    for (const std::vector<float>* layer : floatLayers(s))
      if (layer->size() != n) throw ArchiveError("snapshot: elevation map layer size differs");
    if (s.update_time.size() != n) throw ArchiveError("snapshot: elevation map update_time count differs");
    map.s_ = std::move(s);
  } else {
    a(map.s_);
  }
}
template void ElevationMap::fields(ArchiveWriter&, const ElevationMap&);
template void ElevationMap::fields(ArchiveReader&, ElevationMap&);

}  // namespace terrace
