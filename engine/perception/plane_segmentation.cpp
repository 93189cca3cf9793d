#include "engine/perception/plane_segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <ceres/ceres.h>
#include <deque>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/perception/opencv_util.hpp"

namespace terrace {

namespace {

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
  for (int r = 0; r < k.h; ++r) std::copy_n(&k.m[static_cast<std::size_t>(r) * k.w], k.w, padded.ptr<std::uint8_t>(r + 1) + 1);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(padded, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, cv::Point(k.left - 1, k.top - 1));
  // A 4-connected region is one 8-connected blob: exactly one outer contour.
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point& p : contours.front()) out.push_back(g.cellCenter(p.y, p.x));
  if (signedArea(out) < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

// Convex foothold regions grown inside the region inset by c.foothold_inset
// (see PlaneSegment::polygons).
std::vector<ConvexPolygon> footholdRegions(const RegionMask& k, const GridGeometry& g, const PlaneConfig& c) {
  // The mask on a square crop with two cells of margin, as a grid of its own.
  const int pad = 2, n = std::max(k.h, k.w) + 2 * pad;
  cv::Mat member = cv::Mat::zeros(n, n, CV_8UC1);
  for (int r = 0; r < k.h; ++r) std::copy_n(&k.m[static_cast<std::size_t>(r) * k.w], k.w, member.ptr<std::uint8_t>(r + pad) + pad);
  const int top = k.top - pad, left = k.left - pad;
  GridGeometry crop{n, g.resolution, g.cellCenter(top + n / 2, left + n / 2)};
  // Distance of each member centre to the nearest non-member centre [cells];
  // the region's edge runs half a cell before that centre.
  cv::Mat dt;
  cv::distanceTransform(member, dt, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::vector<float> edge(crop.cells());
  for (int i = 0; i < n * n; ++i) edge[static_cast<std::size_t>(i)] = static_cast<float>((dt.ptr<float>(0)[i] - 0.5) * g.resolution);
  // The bilinear interpolant over a patch between four cell centres is at least
  // its smallest corner up to a few ulps (the 1e-9 margin covers them), so a
  // patch whose corners all clear the inset is free throughout: a point found
  // in one without a division (exact to far less than the 1e-6 cell kept from
  // the patch's sides) needs no interpolation.
  const Eigen::Vector2d corner = g.cellCenter(top, left);  // of crop cell (0, 0)
  const double per_cell = 1.0 / g.resolution;
  std::vector<std::uint8_t> clear(static_cast<std::size_t>(n) * n, 0);  // by the patch's low corner
  // All four corners clear: their minimum does (edge is finite); each cell tested once.
  const double clear_inset = c.foothold_inset * (1.0 + 1e-9);
  std::vector<std::uint8_t> corner_clear(static_cast<std::size_t>(n) * n);
  for (std::size_t i = 0; i < corner_clear.size(); ++i) corner_clear[i] = edge[i] >= clear_inset;
  for (int r = 0; r + 1 < n; ++r)
    for (int col = 0; col + 1 < n; ++col) {
      const std::size_t i = static_cast<std::size_t>(r) * n + col;
      clear[i] = corner_clear[i] & corner_clear[i + 1] & corner_clear[i + n] & corner_clear[i + n + 1];
    }
  const auto inside = [](double u, int& cell) {  // u in a patch [cell, cell + 1), not within 1e-6 of its sides
    cell = static_cast<int>(u);
    return u >= 0.0 && u - cell > 1e-6 && u - cell < 1.0 - 1e-6;
  };
  const auto free = [&](const Eigen::Vector2d& p) {
    int pc, pr;
    if (inside((p.x() - corner.x()) * per_cell, pc) && inside((p.y() - corner.y()) * per_cell, pr) && pc + 1 < n && pr + 1 < n &&
        clear[static_cast<std::size_t>(pr) * n + static_cast<std::size_t>(pc)])
      return true;
    return crop.interpolate(edge, p.x(), p.y()) >= c.foothold_inset;
  };
  // A segment is free if the patches under its bounding box (widened by 1e-6
  // cell) are all clear: `unclear` counts the patches that are not over
  // [0, r) x [0, col), row-major (n + 1)², so that any box takes four reads.
  std::vector<int> unclear(static_cast<std::size_t>(n + 1) * (n + 1), 0);
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col) {
      const std::size_t i = static_cast<std::size_t>(r + 1) * (n + 1) + col + 1;
      unclear[i] = unclear[i - 1] + unclear[i - n - 1] - unclear[i - n - 2] + !clear[static_cast<std::size_t>(r) * n + col];
    }
  const auto segmentFree = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double u0 = (std::min(a.x(), b.x()) - corner.x()) * per_cell - 1e-6, u1 = (std::max(a.x(), b.x()) - corner.x()) * per_cell + 1e-6;
    const double v0 = (std::min(a.y(), b.y()) - corner.y()) * per_cell - 1e-6, v1 = (std::max(a.y(), b.y()) - corner.y()) * per_cell + 1e-6;
    if (!(u0 >= 0.0 && v0 >= 0.0 && u1 < n - 1 && v1 < n - 1)) return false;
    const std::size_t c0 = static_cast<std::size_t>(u0), c1 = static_cast<std::size_t>(u1) + 1;
    const std::size_t r0 = static_cast<std::size_t>(v0), r1 = static_cast<std::size_t>(v1) + 1;
    const std::size_t w = static_cast<std::size_t>(n) + 1;
    return unclear[r1 * w + c1] - unclear[r0 * w + c1] - unclear[r1 * w + c0] + unclear[r0 * w + c0] == 0;
  };
  // Holes: non-member cells the crop's border cannot reach through non-members.
  cv::Mat outside = member.clone();
  cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(2), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  // Column by column: sorted by x already, which spares growConvexRegion its sort (detail::obstaclesByX).
  std::vector<Eigen::Vector2d> holes;
  const std::uint8_t* const reached = outside.ptr<std::uint8_t>(0);
  const bool any_hole = std::find(reached, reached + static_cast<std::size_t>(n) * n, 0) != reached + static_cast<std::size_t>(n) * n;
  for (int col = 0; any_hole && col < n; ++col)
    for (int r = 0; r < n; ++r)
      if (reached[static_cast<std::size_t>(r) * n + col] == 0) holes.push_back(g.cellCenter(top + r, left + col));

  std::vector<ConvexPolygon> out;
  const double room = c.foothold_inset + 0.25 * g.resolution;  // a seed needs this much distance to the edge
  // Free cells whose centre no polygon grown so far covers; only these can seed
  // or shape a polygon (a covered cell that is not free never matters).
  std::vector<std::uint8_t> open(static_cast<std::size_t>(n) * n);
  std::vector<int> candidates;  // cells with room for a seed, in scan order
  std::vector<double> depth, near;  // per candidate: its room, capped at `ample`; its band of distance to the map centre
  const double ample = c.foothold_inset + c.seed_room;
  for (int i = 0; i < n * n; ++i) {
    open[static_cast<std::size_t>(i)] = edge[static_cast<std::size_t>(i)] >= c.foothold_inset;
    if (edge[static_cast<std::size_t>(i)] >= room) {
      candidates.push_back(i);
      depth.push_back(std::min(static_cast<double>(edge[static_cast<std::size_t>(i)]), ample));
      near.push_back(std::floor((g.cellCenter(top + i / n, left + i % n) - g.origin).norm() / c.seed_band));
    }
  }
  std::vector<int> queue;
  while (static_cast<int>(out.size()) < c.max_polygons) {
    // The uncovered member cell deepest inside the region, depths capped at
    // `ample`; on ties the one in the band nearest the map centre (the
    // robot), the deepest in it, then first in scan order: a long tread has
    // equally deep cells along all of it, and its few polygons belong where
    // the robot will step, not at its scan-order end; in a band, the deepest
    // seed starts the polygon largest (fewest sweeps).
    int best = -1;
    const auto edgeOf = [&](std::size_t j) { return edge[static_cast<std::size_t>(candidates[j])]; };
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      if (!open[static_cast<std::size_t>(candidates[j])]) continue;
      const std::size_t b = static_cast<std::size_t>(best);
      if (best < 0 || depth[j] > depth[b] ||
          (depth[j] == depth[b] && (near[j] < near[b] || (near[j] == near[b] && edgeOf(j) > edgeOf(b)))))
        best = static_cast<int>(j);
    }
    if (best < 0) break;
    const double best_d = edge[static_cast<std::size_t>(candidates[static_cast<std::size_t>(best)])];
    best = candidates[static_cast<std::size_t>(best)];
    // Start elongated like the free, uncovered cells 4-connected to the seed
    // (principal axes, √ of the spread ratio).
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    queue.assign(1, best);
    open[static_cast<std::size_t>(best)] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int i = queue[head], r = i / n, col = i % n;
      const Eigen::Vector2d p = g.cellCenter(top + r, left + col);
      mean += p;
      second += p * p.transpose();
      // Up, left, right, down, where they exist.
      const int nb[4] = {r > 0 ? i - n : -1, col > 0 ? i - 1 : -1, col + 1 < n ? i + 1 : -1, r + 1 < n ? i + n : -1};
      for (const int j : nb) {
        if (j < 0 || !open[static_cast<std::size_t>(j)]) continue;
        open[static_cast<std::size_t>(j)] = 0;
        queue.push_back(j);
      }
    }
    mean /= static_cast<double>(queue.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(second / static_cast<double>(queue.size()) - mean * mean.transpose());
    const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(1e-12);
    const Eigen::Matrix2d shape = es.eigenvectors() * Eigen::Vector2d(std::sqrt(ev(0) / ev(1)), 1.0).asDiagonal();
    const Eigen::Vector2d seed = g.cellCenter(top + best / n, left + best % n);
    ConvexPolygon poly = growConvexRegion(seed, 0.5 * (best_d - c.foothold_inset), free, holes, c.growing, shape, segmentFree);
    if (poly.area() < c.min_polygon_area) break;
    for (const int i : queue) open[static_cast<std::size_t>(i)] = 1;  // the search above only visited them
    // Cells the polygon covers: only those in its bounding box, widened by a
    // cell so that rounding in contains() cannot reach past it.
    Eigen::Vector2d lo = poly.vertices.front(), hi = lo;
    for (const Eigen::Vector2d& v : poly.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const auto below = [&](double w, double w0) {  // the last crop row/col at or before w, clamped to [−1, n]
      return static_cast<int>(std::clamp(std::floor((w - w0) / g.resolution), -1.0, static_cast<double>(n)));
    };
    const int c0 = std::max(0, below(lo.x(), corner.x()) - 1), c1 = std::min(n - 1, below(hi.x(), corner.x()) + 1);
    const int r0 = std::max(0, below(lo.y(), corner.y()) - 1), r1 = std::min(n - 1, below(hi.y(), corner.y()) + 1);
    // Along a row, contains() holds on an interval of columns: each edge's test A_i·p + b_i ≥ 0, as
    // rounded, is monotone in p.x, and the cell centres' x grows with the column. So the open cells
    // it covers are those from the first open covered one to the last, found from either end.
    for (int r = r0; r <= r1; ++r) {
      std::uint8_t* const row = &open[static_cast<std::size_t>(r) * n];
      const auto covered = [&](int col) { return row[col] && poly.contains(g.cellCenter(top + r, left + col)); };
      int first = c0, last = c1;
      while (first <= c1 && !covered(first)) ++first;
      while (last > first && !covered(last)) --last;
      for (int col = first; col <= last; ++col) row[col] = 0;
    }
    out.push_back(std::move(poly));
  }
  // Largest first (stable: equal areas keep the order they were grown in).
  std::stable_sort(out.begin(), out.end(), [](const ConvexPolygon& a, const ConvexPolygon& b) { return a.area() > b.area(); });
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
  std::vector<Eigen::Vector3d> points;  // each is needed twice
  points.reserve(s.cells.size());
  for (int idx : s.cells) points.push_back(cellPoint(map, g, idx));
  s.centroid.setZero();
  for (const Eigen::Vector3d& p : points) s.centroid += p;
  s.centroid /= count;
  // The covariance's six distinct sums (d_i·d_j = d_j·d_i: the mirrored ones are the same bits).
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - s.centroid;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    xz += d.x() * d.z();
    yy += d.y() * d.y();
    yz += d.y() * d.z();
    zz += d.z() * d.z();
  }
  Eigen::Matrix3d cov;
  cov << xx, xy, xz, xy, yy, yz, xz, yz, zz;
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

// One cell's signed distance to the plane n·p = d (p relative to the segment's
// centroid), with its analytic Jacobian; n is kept unit by a SphereManifold.
class PointToPlane final : public ceres::SizedCostFunction<1, 3, 1> {
 public:
  explicit PointToPlane(const Eigen::Vector3d& p) : p_(p) {}
  bool Evaluate(double const* const* x, double* residual, double** jacobians) const override {
    residual[0] = p_.dot(Eigen::Map<const Eigen::Vector3d>(x[0])) - x[1][0];
    if (jacobians && jacobians[0])
      for (int k = 0; k < 3; ++k) jacobians[0][k] = p_(k);
    if (jacobians && jacobians[1]) jacobians[1][0] = -1.0;
    return true;
  }

 private:
  Eigen::Vector3d p_;
};

// The robust refinement of a PCA plane (PlaneConfig::robust_scale): updates normal and offset.
void refinePlane(const ElevationMapState& map, const GridGeometry& g, const PlaneConfig& c, PlaneSegment& s) {
  if (!(c.robust_scale > 0.0) || s.degenerate || s.cells.size() < 4) return;
  const std::size_t stride = std::max<std::size_t>(1, (s.cells.size() + c.robust_max_cells - 1) / std::max(1, c.robust_max_cells));
  std::deque<PointToPlane> residuals;  // Ceres cost functions do not move
  for (std::size_t i = 0; i < s.cells.size(); i += stride) residuals.emplace_back(cellPoint(map, g, s.cells[i]) - s.centroid);
  double normal[3] = {s.normal.x(), s.normal.y(), s.normal.z()};
  double offset = 0.0;  // relative to the centroid
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::CauchyLoss loss(c.robust_scale);
  ceres::SphereManifold<3> sphere;
  for (PointToPlane& r : residuals) problem.AddResidualBlock(&r, &loss, normal, &offset);
  problem.SetManifold(normal, &sphere);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 10;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  Eigen::Vector3d n(normal[0], normal[1], normal[2]);
  if (!summary.IsSolutionUsable() || !n.allFinite() || !(n.norm() > 0.5)) return;
  n.normalize();
  if (n.z() < 0.0) n = -n, offset = -offset;
  s.normal = n;
  s.offset = n.dot(s.centroid) + offset;
}

// Unit normal of the local plane of cell i (analyseTerrain's fit).
Eigen::Vector3d localNormal(const TerrainLayers& L, int i) {
  return Eigen::Vector3d(-L.gradient_x[static_cast<std::size_t>(i)], -L.gradient_y[static_cast<std::size_t>(i)], 1.0)
      .normalized();
}

// Splits a component's cells (ascending, as segmentPlanes collects them) into regions of consistent
// local normal (see the header), each with its cells ascending, the regions in ascending order of their
// first cell.
std::vector<std::vector<int>> splitByNormals(const std::vector<int>& cells, const TerrainLayers& L,
                                             double max_deviation_deg) {
  const int n = L.size;
  const int count = static_cast<int>(cells.size());
  // Seeds: positions in `cells` by ascending roughness, ties in order (a stable sort). A roughness
  // that is finite and ≥ 0 (analyseTerrain's, for every steppable cell) orders like its bits, so one
  // sort of (bits, position) keys gives that order without a stable sort's merging.
  std::vector<int> seeds(static_cast<std::size_t>(count));
  std::vector<std::uint64_t> keys(static_cast<std::size_t>(count));
  bool packable = true;
  for (int k = 0; k < count; ++k) {
    const float rough = L.roughness[static_cast<std::size_t>(cells[static_cast<std::size_t>(k)])];
    packable = packable && rough >= 0.0f && rough <= std::numeric_limits<float>::max();
    const std::uint32_t bits = rough == 0.0f ? 0u : std::bit_cast<std::uint32_t>(rough);  // −0 as +0
    keys[static_cast<std::size_t>(k)] = static_cast<std::uint64_t>(bits) << 32 | static_cast<std::uint32_t>(k);
  }
  if (packable) {
    std::sort(keys.begin(), keys.end());
    for (int k = 0; k < count; ++k) seeds[static_cast<std::size_t>(k)] = static_cast<int>(keys[static_cast<std::size_t>(k)] & 0xffffffffu);
  } else {
    for (int k = 0; k < count; ++k) seeds[static_cast<std::size_t>(k)] = k;
    std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) {
      return L.roughness[static_cast<std::size_t>(cells[static_cast<std::size_t>(a)])] <
             L.roughness[static_cast<std::size_t>(cells[static_cast<std::size_t>(b)])];
    });
  }
  // Per grid cell its position in `cells` (−1 outside the component); per position the local normal
  // (computed once, not at every neighbour test) and the region it joined (−1 = unassigned).
  std::vector<int> position(L.steppable.size(), -1);
  std::vector<Eigen::Vector3d> normals(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    position[static_cast<std::size_t>(cells[static_cast<std::size_t>(k)])] = k;
    normals[static_cast<std::size_t>(k)] = localNormal(L, cells[static_cast<std::size_t>(k)]);
  }
  std::vector<int> region_of(static_cast<std::size_t>(count), -1);
  const double min_cos = std::cos(max_deviation_deg * M_PI / 180.0);
  int regions_grown = 0;
  std::vector<int> queue;  // grid indices
  for (const int seed : seeds) {
    if (region_of[static_cast<std::size_t>(seed)] >= 0) continue;
    const int id = regions_grown++;
    const Eigen::Vector3d& n_seed = normals[static_cast<std::size_t>(seed)];
    region_of[static_cast<std::size_t>(seed)] = id;
    queue.assign(1, cells[static_cast<std::size_t>(seed)]);
    for (std::size_t head = 0; head < queue.size(); ++head) {  // breadth-first, fixed neighbour order
      const int r = queue[head] / n, c = queue[head] % n;
      const int nb[4][2] = {{r - 1, c}, {r, c - 1}, {r, c + 1}, {r + 1, c}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n) continue;
        const int j = q[0] * n + q[1], k = position[static_cast<std::size_t>(j)];
        if (k < 0 || region_of[static_cast<std::size_t>(k)] >= 0 || normals[static_cast<std::size_t>(k)].dot(n_seed) < min_cos) continue;
        region_of[static_cast<std::size_t>(k)] = id;
        queue.push_back(j);
      }
    }
  }
  // Regions by one ascending pass over the cells: each is met first at its first cell, so they come
  // out in that order, each ascending, without sorting.
  std::vector<int> slot(static_cast<std::size_t>(regions_grown), -1);
  std::vector<std::vector<int>> regions;
  for (int k = 0; k < count; ++k) {
    int& s = slot[static_cast<std::size_t>(region_of[static_cast<std::size_t>(k)])];
    if (s < 0) {
      s = static_cast<int>(regions.size());
      regions.emplace_back();
    }
    regions[static_cast<std::size_t>(s)].push_back(cells[static_cast<std::size_t>(k)]);
  }
  return regions;
}

}  // namespace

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

PlaneSegmentation segmentPlanes(const TerrainLayers& layers, const ElevationMapState& map, const PlaneConfig& c, SplitLoop* split) {
  const int n = layers.size;
  const std::size_t cells = static_cast<std::size_t>(n) * (n > 0 ? n : 0);
  if (n <= 0 || layers.steppable.size() != cells || layers.gradient_x.size() != cells ||
      layers.gradient_y.size() != cells || layers.roughness.size() != cells || map.height.size() != cells ||
      (!map.offset_x.empty() && (map.offset_x.size() != cells || map.offset_y.size() != cells)))
    throw std::invalid_argument("segmentPlanes: layers and map sizes disagree");
  if (c.min_cells < 1 || c.max_polygons < 0 || !(c.foothold_inset >= 0.0) || !(c.seed_room >= 0.0) || !(c.seed_band > 0.0) || !(c.min_polygon_area > 0.0) ||
      c.growing.vertices < 3 || !(c.growing.growth > 1.0) || !(c.growing.sample_step > 0.0) || !(c.max_plane_rms >= 0.0) ||
      !(c.max_normal_deviation_deg >= 0.0) || c.robust_max_cells < 1)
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
  // A region's verdict, and its plane (fit) if large and flat enough.
  enum class Verdict { Kept, TooSmall, TooRough };
  struct Candidate {
    Verdict verdict;
    PlaneSegment plane;
  };
  auto consider = [&](int label, std::vector<int> region) {
    Candidate k{Verdict::Kept, {}};
    PlaneSegment& s = k.plane;
    s.label = label;
    s.cell_count = static_cast<int>(region.size());
    s.cells = std::move(region);
    if (s.cell_count < c.min_cells) {
      k.verdict = Verdict::TooSmall;
    } else {
      fitPlane(map, out.grid, s);
      if (s.rms > c.max_plane_rms) k.verdict = Verdict::TooRough;
    }
    return k;
  };
  // Component by component, a too rough one split by its normals.
  std::vector<std::vector<Candidate>> candidates(static_cast<std::size_t>(std::max(count, 1)));
  std::vector<PlaneSegment*> by_size;  // the kept planes, to be sorted
  for (int l = 1; l < count; ++l) {
    std::vector<Candidate>& mine = candidates[static_cast<std::size_t>(l)];
    mine.push_back(consider(l, members[static_cast<std::size_t>(l)]));
    if (mine.front().verdict == Verdict::TooRough)
      for (std::vector<int>& region : splitByNormals(members[static_cast<std::size_t>(l)], layers, c.max_normal_deviation_deg))
        mine.push_back(consider(l, std::move(region)));
    for (Candidate& k : mine)
      if (k.verdict == Verdict::Kept) by_size.push_back(&k.plane);
  }
  // Each kept plane's two independent jobs (they write different fields): the
  // robust refinement, and the outline with its foothold polygons. Over two
  // threads, the largest planes first (their jobs cost the most).
  std::stable_sort(by_size.begin(), by_size.end(), [](const PlaneSegment* a, const PlaneSegment* b) { return a->cell_count > b->cell_count; });
  const auto job = [&](int j) {
    PlaneSegment& s = *by_size[static_cast<std::size_t>(j / 2)];
    if (j % 2 == 1) {
      refinePlane(map, out.grid, c, s);
      return;
    }
    const RegionMask m = regionMask(s.cells, n);
    s.boundary = boundaryPolygon(m, out.grid);
    s.polygons = footholdRegions(m, out.grid, c);
  };
  const int jobs = 2 * static_cast<int>(by_size.size());
  if (split) split->runEach(jobs, job);
  else
    for (int j = 0; j < jobs; ++j) job(j);
  // The planes in component order.
  for (int l = 1; l < count; ++l) {
    const std::vector<Candidate>& mine = candidates[static_cast<std::size_t>(l)];
    out.split += mine.front().verdict == Verdict::TooRough;
    for (std::size_t j = 0; j < mine.size(); ++j) {
      const Verdict v = mine[j].verdict;
      out.rejected_small += v == Verdict::TooSmall;
      out.rejected_rough += j > 0 && v == Verdict::TooRough;
      if (v != Verdict::Kept) continue;
      const int seg = static_cast<int>(out.planes.size());
      for (int idx : mine[j].plane.cells) {
        out.segment[static_cast<std::size_t>(idx)] = seg;
        out.refined_steppable[static_cast<std::size_t>(idx)] = 1;
      }
      out.planes.push_back(std::move(candidates[static_cast<std::size_t>(l)][j].plane));
    }
  }
  return out;
}

}  // namespace terrace
