#include "engine/perception/plane_segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/perception/opencv_util.hpp"

namespace terrace {

namespace {

// Inclusive cell rectangle in local (bounding-box) coordinates.
struct CellRect {
  int r0 = 0, c0 = 0, r1 = -1, c1 = -1;
  int area() const { return (r1 - r0 + 1) * (c1 - c0 + 1); }
};

// Largest-area rectangle of available cells with both sides ≥ min_side (0 area: none), by the
// histogram-and-stack method per bottom row: it meets every maximal rectangle, and the optimum under
// the side limits is maximal (growing a rectangle never shortens a side).
CellRect largestRectangle(const std::vector<std::uint8_t>& avail, int h, int w, int min_side) {
  CellRect best;
  int best_area = 0;
  std::vector<int> height(static_cast<std::size_t>(w), 0), stack;
  stack.reserve(static_cast<std::size_t>(w) + 1);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) height[c] = avail[static_cast<std::size_t>(r) * w + c] ? height[c] + 1 : 0;
    stack.clear();
    for (int c = 0; c <= w; ++c) {
      const int hc = c < w ? height[c] : 0;
      while (!stack.empty() && height[stack.back()] >= hc) {
        const int hh = height[stack.back()];
        stack.pop_back();
        const int left = stack.empty() ? 0 : stack.back() + 1, width = c - left;
        if (hh >= min_side && width >= min_side && hh * width > best_area) {
          best_area = hh * width;
          best = {r - hh + 1, left, r, c - 1};
        }
      }
      stack.push_back(c);
    }
  }
  return best;
}

// Signed area (positive = counter-clockwise) of a closed polygon.
double signedArea(const std::vector<Eigen::Vector2d>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& p = v[i];
    const Eigen::Vector2d& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// A region's mask cropped to its bounding box, 1 = member.
struct RegionMask {
  int top = 0, left = 0, h = 0, w = 0;
  std::vector<std::uint8_t> m;
};
RegionMask regionMask(const std::vector<int>& cells, int n) {
  int r0 = n, r1 = -1, c0 = n, c1 = -1;
  for (int i : cells) {
    r0 = std::min(r0, i / n);
    r1 = std::max(r1, i / n);
    c0 = std::min(c0, i % n);
    c1 = std::max(c1, i % n);
  }
  RegionMask k{r0, c0, r1 - r0 + 1, c1 - c0 + 1, {}};
  k.m.assign(static_cast<std::size_t>(k.h) * k.w, 0);
  for (int i : cells) k.m[static_cast<std::size_t>(i / n - r0) * k.w + (i % n - c0)] = 1;
  return k;
}

std::vector<Eigen::Vector2d> boundaryPolygon(const RegionMask& k, const GridGeometry& g) {
  // One pixel of zero padding so the tracing never touches the image border.
  cv::Mat padded = cv::Mat::zeros(k.h + 2, k.w + 2, CV_8UC1);
  for (int r = 0; r < k.h; ++r)
    for (int c = 0; c < k.w; ++c) padded.at<std::uint8_t>(r + 1, c + 1) = k.m[static_cast<std::size_t>(r) * k.w + c];
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(padded, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, cv::Point(k.left - 1, k.top - 1));
  // A 4-connected region is one 8-connected blob: exactly one outer contour.
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point& p : contours.front()) out.push_back(g.cellCenter(p.y, p.x));
  if (signedArea(out) < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<ConvexPolygon> convexPieces(RegionMask k, const GridGeometry& g, const PlaneConfig& c) {
  std::vector<ConvexPolygon> out;
  while (static_cast<int>(out.size()) < c.max_polygons) {
    const CellRect R = largestRectangle(k.m, k.h, k.w, c.min_polygon_side);
    if (R.area() <= 0) break;
    for (int r = R.r0; r <= R.r1; ++r)
      for (int col = R.c0; col <= R.c1; ++col) k.m[static_cast<std::size_t>(r) * k.w + col] = 0;
    const Eigen::Vector2d lo = g.cellCenter(k.top + R.r0, k.left + R.c0), hi = g.cellCenter(k.top + R.r1, k.left + R.c1);
    out.push_back(ConvexPolygon::fromVertices({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}));
  }
  return out;
}

// The world point of a cell used by the fits: centre + point-centroid offset, height.
Eigen::Vector3d cellPoint(const ElevationMapState& map, const GridGeometry& g, int idx) {
  const Eigen::Vector2d xy = g.cellCenter(idx / g.size, idx % g.size) + map.centroidOffset(static_cast<std::size_t>(idx));
  return Eigen::Vector3d(xy.x(), xy.y(), static_cast<double>(map.height[static_cast<std::size_t>(idx)]));
}

// Plane through the cells by PCA (see the header); fills centroid, normal, offset, rms, degenerate.
void fitPlane(const ElevationMapState& map, const GridGeometry& g, PlaneSegment& s) {
  const double count = static_cast<double>(s.cells.size());
  s.centroid.setZero();
  for (int idx : s.cells) s.centroid += cellPoint(map, g, idx);
  s.centroid /= count;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int idx : s.cells) {
    const Eigen::Vector3d d = cellPoint(map, g, idx) - s.centroid;
    cov += d * d.transpose();
  }
  cov /= count;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // eigenvalues ascending
  const Eigen::Vector3d ev = es.eigenvalues();
  Eigen::Vector3d normal = es.eigenvectors().col(0);
  s.degenerate = !(ev(1) > 1e-9 * std::max(ev(2), 1e-30));
  if (s.degenerate) {
    // Collinear cells: every plane through the line fits; take the most upward one.
    const Eigen::Vector3d e0 = es.eigenvectors().col(0), e1 = es.eigenvectors().col(1);
    const Eigen::Vector3d up = e0 * e0.z() + e1 * e1.z();
    normal = up.norm() > 1e-12 ? up.normalized() : Eigen::Vector3d::UnitZ();
  }
  if (normal.z() < 0.0) normal = -normal;
  s.normal = normal;
  s.offset = normal.dot(s.centroid);
  s.rms = std::sqrt(std::max(0.0, ev(0)));
}

// Unit normal of the local plane of cell i (analyseTerrain's fit).
Eigen::Vector3d localNormal(const TerrainLayers& L, int i) {
  return Eigen::Vector3d(-L.gradient_x[static_cast<std::size_t>(i)], -L.gradient_y[static_cast<std::size_t>(i)], 1.0)
      .normalized();
}

// Splits a component's cells into regions of consistent local normal (see the header), each with
// its cells ascending, the regions in ascending order of their first cell.
std::vector<std::vector<int>> splitByNormals(const std::vector<int>& cells, const TerrainLayers& L,
                                             double max_deviation_deg) {
  const int n = L.size;
  std::vector<int> seeds = cells;
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) {
    return L.roughness[static_cast<std::size_t>(a)] < L.roughness[static_cast<std::size_t>(b)];
  });
  // 0 = not in the component, 1 = unassigned member, 2 = assigned.
  std::vector<std::uint8_t> state(L.steppable.size(), 0);
  for (int i : cells) state[static_cast<std::size_t>(i)] = 1;
  const double min_cos = std::cos(max_deviation_deg * M_PI / 180.0);
  std::vector<std::vector<int>> regions;
  for (int seed : seeds) {
    if (state[static_cast<std::size_t>(seed)] != 1) continue;
    const Eigen::Vector3d n_seed = localNormal(L, seed);
    std::vector<int> region{seed};
    state[static_cast<std::size_t>(seed)] = 2;
    for (std::size_t head = 0; head < region.size(); ++head) {  // breadth-first, fixed neighbour order
      const int r = region[head] / n, c = region[head] % n;
      const int nb[4][2] = {{r - 1, c}, {r, c - 1}, {r, c + 1}, {r + 1, c}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n) continue;
        const int j = q[0] * n + q[1];
        if (state[static_cast<std::size_t>(j)] != 1 || localNormal(L, j).dot(n_seed) < min_cos) continue;
        state[static_cast<std::size_t>(j)] = 2;
        region.push_back(j);
      }
    }
    std::sort(region.begin(), region.end());
    regions.push_back(std::move(region));
  }
  std::sort(regions.begin(), regions.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return regions;
}

}  // namespace

ConvexPolygon ConvexPolygon::fromVertices(std::vector<Eigen::Vector2d> ccw) {
  ConvexPolygon p;
  const int m = static_cast<int>(ccw.size());
  p.A.resize(m, 2);
  p.b.resize(m);
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector2d d = ccw[static_cast<std::size_t>((i + 1) % m)] - ccw[static_cast<std::size_t>(i)];
    const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()).normalized();  // left of the edge
    p.A.row(i) = inward.transpose();
    p.b(i) = -inward.dot(ccw[static_cast<std::size_t>(i)]);
  }
  p.vertices = std::move(ccw);
  return p;
}

bool ConvexPolygon::contains(const Eigen::Vector2d& p) const {
  return vertices.size() >= 3 && ((A * p + b).array() >= 0.0).all();
}

Eigen::Vector2d ConvexPolygon::project(const Eigen::Vector2d& p) const {
  if (contains(p) || vertices.empty()) return p;
  // Outside a convex polygon the nearest point lies on its boundary: the nearest over the edges.
  Eigen::Vector2d best = vertices.front();
  double best_d2 = (p - best).squaredNorm();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d e = vertices[(i + 1) % vertices.size()] - a;
    const double t = std::clamp(e.dot(p - a) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * e;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

double PlaneSegment::heightAt(double x, double y) const {
  if (!(normal.z() >= 1e-6)) return std::numeric_limits<double>::quiet_NaN();
  return (offset - normal.x() * x - normal.y() * y) / normal.z();
}

int PlaneSegmentation::planeAt(double x, double y) const {
  int r, c;
  if (!grid.cellOf(x, y, r, c) || segment.size() != grid.cells()) return -1;
  return segment[static_cast<std::size_t>(r) * grid.size + c];
}

Foothold PlaneSegmentation::foothold(const Eigen::Vector2d& p) const {
  const int under = planeAt(p.x(), p.y());
  const bool own = under >= 0 && !planes[static_cast<std::size_t>(under)].polygons.empty();
  const int first = own ? under : 0, last = own ? under + 1 : static_cast<int>(planes.size());
  Foothold f;
  for (int k = first; k < last; ++k) {
    const std::vector<ConvexPolygon>& polys = planes[static_cast<std::size_t>(k)].polygons;
    for (int j = 0; j < static_cast<int>(polys.size()); ++j) {
      const Eigen::Vector2d q = polys[static_cast<std::size_t>(j)].project(p);
      const double d = (p - q).norm();
      if (d < f.distance) {
        f.plane = k;
        f.polygon = j;
        f.projection = q;
        f.distance = d;
      }
    }
  }
  f.under = f.plane >= 0 && f.plane == under;
  return f;
}

PlaneSegmentation segmentPlanes(const TerrainLayers& layers, const ElevationMapState& map, const PlaneConfig& c) {
  const int n = layers.size;
  const std::size_t cells = static_cast<std::size_t>(n) * (n > 0 ? n : 0);
  if (n <= 0 || layers.steppable.size() != cells || layers.gradient_x.size() != cells ||
      layers.gradient_y.size() != cells || layers.roughness.size() != cells || map.height.size() != cells ||
      (!map.offset_x.empty() && (map.offset_x.size() != cells || map.offset_y.size() != cells)))
    throw std::invalid_argument("segmentPlanes: layers and map sizes disagree");
  if (c.min_cells < 1 || c.min_polygon_side < 1 || c.max_polygons < 0 || !(c.max_plane_rms >= 0.0) ||
      !(c.max_normal_deviation_deg >= 0.0))
    throw std::invalid_argument("segmentPlanes: bad PlaneConfig");
  PlaneSegmentation out;
  out.grid = GridGeometry{n, layers.resolution, map.origin};
  out.segment.assign(cells, -1);
  out.refined_steppable.assign(cells, 0);

  ensureOpenCvSingleThreaded();
  cv::Mat mask(n, n, CV_8UC1);
  for (std::size_t i = 0; i < cells; ++i) mask.data[i] = layers.steppable[i] ? 1 : 0;
  cv::Mat labels;
  const int count = cv::connectedComponents(mask, labels, 4, CV_32S);

  // Cells of every label, in row-major order (one pass over the grid).
  std::vector<std::vector<int>> members(static_cast<std::size_t>(std::max(count, 1)));
  const std::int32_t* lab = labels.ptr<std::int32_t>(0);
  for (int i = 0; i < n * n; ++i)
    if (lab[i] > 0) members[static_cast<std::size_t>(lab[i])].push_back(i);
  // Keeps a region as a plane if it is large and flat enough.
  enum class Verdict { Kept, TooSmall, TooRough };
  auto consider = [&](int label, std::vector<int> region) {
    PlaneSegment s;
    s.label = label;
    s.cell_count = static_cast<int>(region.size());
    s.cells = std::move(region);
    if (s.cell_count < c.min_cells) return Verdict::TooSmall;
    fitPlane(map, out.grid, s);
    if (s.rms > c.max_plane_rms) return Verdict::TooRough;
    const RegionMask k = regionMask(s.cells, n);
    s.boundary = boundaryPolygon(k, out.grid);
    s.polygons = convexPieces(k, out.grid, c);
    const int seg = static_cast<int>(out.planes.size());
    for (int idx : s.cells) {
      out.segment[static_cast<std::size_t>(idx)] = seg;
      out.refined_steppable[static_cast<std::size_t>(idx)] = 1;
    }
    out.planes.push_back(std::move(s));
    return Verdict::Kept;
  };
  for (int l = 1; l < count; ++l) {
    const Verdict v = consider(l, members[static_cast<std::size_t>(l)]);
    out.rejected_small += v == Verdict::TooSmall;
    if (v != Verdict::TooRough) continue;
    ++out.split;
    for (std::vector<int>& region : splitByNormals(members[static_cast<std::size_t>(l)], layers, c.max_normal_deviation_deg)) {
      const Verdict w = consider(l, std::move(region));
      out.rejected_small += w == Verdict::TooSmall;
      out.rejected_rough += w == Verdict::TooRough;
    }
  }
  return out;
}

}  // namespace terrace
