#include "engine/perception/terrain_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace terrace {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int squareSide(std::size_t n) {
  const int s = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  if (s <= 0 || static_cast<std::size_t>(s) * static_cast<std::size_t>(s) != n)
    throw std::invalid_argument("terrain analysis: grid is not a non-empty square");
  return s;
}

// Single-threaded OpenCV for bit-reproducible results (see header).
void ensureOpenCvSingleThreaded() {
  static std::once_flag once;
  std::call_once(once, [] { cv::setNumThreads(0); });
}

}  // namespace

TerrainLayers analyseTerrain(const ElevationMapState& map, double resolution, const SteppabilityConfig& c) {
  if (!(resolution > 0.0)) throw std::invalid_argument("analyseTerrain: resolution must be > 0");
  if (c.window < 3 || c.window % 2 == 0) throw std::invalid_argument("analyseTerrain: window must be odd and >= 3");
  const int n = squareSide(map.height.size());
  const int half = c.window / 2;
  const std::size_t cells = static_cast<std::size_t>(n) * n;

  TerrainLayers L;
  L.size = n;
  L.resolution = resolution;
  L.slope_deg.assign(cells, kNaN);
  L.roughness.assign(cells, kNaN);
  L.step_height.assign(cells, kNaN);
  L.steppable.assign(cells, 0);

  const int wmax = c.window * c.window;
  Eigen::MatrixXd A(wmax, 3);
  Eigen::VectorXd z(wmax);
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col) {
      const std::size_t idx = static_cast<std::size_t>(r) * n + col;
      if (std::isnan(map.height[idx])) continue;
      // Gather the observed cells of the window in (row, col) order.
      int m = 0;
      double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin, sum = 0.0;
      for (int dr = -half; dr <= half; ++dr) {
        const int rr = r + dr;
        if (rr < 0 || rr >= n) continue;
        for (int dc = -half; dc <= half; ++dc) {
          const int cc = col + dc;
          if (cc < 0 || cc >= n) continue;
          const float h = map.height[static_cast<std::size_t>(rr) * n + cc];
          if (std::isnan(h)) continue;
          A(m, 0) = dc * resolution;
          A(m, 1) = dr * resolution;
          A(m, 2) = 1.0;
          z(m) = h;
          hmin = std::min(hmin, static_cast<double>(h));
          hmax = std::max(hmax, static_cast<double>(h));
          sum += h;
          ++m;
        }
      }
      const double step = hmax - hmin;
      L.step_height[idx] = static_cast<float>(step);
      if (m < 3) continue;
      const double mean = sum / m;
      const Eigen::MatrixXd Am = A.topRows(m);
      const Eigen::VectorXd zm = z.head(m).array() - mean;
      // Column-pivoting QR: deterministic, and its rank tells collinear windows.
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Am);
      qr.setThreshold(1e-9);
      if (qr.rank() < 3) continue;
      const Eigen::Vector3d p = qr.solve(zm);
      const double grad = std::hypot(p(0), p(1));
      const double slope = std::atan(grad) * 180.0 / M_PI;
      const double rms = std::sqrt((Am * p - zm).squaredNorm() / m);
      L.slope_deg[idx] = static_cast<float>(slope);
      L.roughness[idx] = static_cast<float>(rms);
      L.steppable[idx] = (slope <= c.max_slope_deg && rms <= c.max_roughness && step <= c.max_step) ? 1 : 0;
    }
  return L;
}

SignedDistanceField signedDistance(const TerrainLayers& layers, const Eigen::Vector2d& map_origin) {
  const int n = layers.size;
  const std::size_t cells = static_cast<std::size_t>(n) * (n > 0 ? n : 0);
  if (n <= 0 || layers.steppable.size() != cells)
    throw std::invalid_argument("signedDistance: steppable layer does not match size");
  SignedDistanceField f;
  f.size = n;
  f.resolution = layers.resolution;
  f.origin = map_origin;
  f.value.assign(cells, 0.0f);

  std::size_t free_count = 0;
  for (std::uint8_t s : layers.steppable) free_count += s ? 1 : 0;
  f.any_free = free_count > 0;
  const float bound = static_cast<float>(n * std::sqrt(2.0) * layers.resolution);
  if (free_count == 0 || free_count == cells) {
    std::fill(f.value.begin(), f.value.end(), free_count == 0 ? -bound : bound);
    return f;
  }

  ensureOpenCvSingleThreaded();
  cv::Mat free_mask(n, n, CV_8UC1), obstacle_mask(n, n, CV_8UC1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const bool fr = layers.steppable[static_cast<std::size_t>(r) * n + c] != 0;
      free_mask.at<std::uint8_t>(r, c) = fr ? 255 : 0;
      obstacle_mask.at<std::uint8_t>(r, c) = fr ? 0 : 255;
    }
  // distanceTransform: per non-zero pixel, the distance to the nearest zero pixel.
  cv::Mat to_obstacle, to_free;
  cv::distanceTransform(free_mask, to_obstacle, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(obstacle_mask, to_free, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const double res = layers.resolution;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double v = (static_cast<double>(to_obstacle.at<float>(r, c)) - to_free.at<float>(r, c)) * res;
      f.value[static_cast<std::size_t>(r) * n + c] = static_cast<float>(std::clamp(v, -double(bound), double(bound)));
    }
  return f;
}

PlaneSegmentation segmentPlanes(const TerrainLayers& layers, const ElevationMapState& map, int min_cells) {
  const int n = layers.size;
  const std::size_t cells = static_cast<std::size_t>(n) * (n > 0 ? n : 0);
  if (n <= 0 || layers.steppable.size() != cells || map.height.size() != cells)
    throw std::invalid_argument("segmentPlanes: layers and map sizes disagree");
  PlaneSegmentation out;
  out.size = n;
  out.segment.assign(cells, -1);

  ensureOpenCvSingleThreaded();
  cv::Mat mask(n, n, CV_8UC1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) mask.at<std::uint8_t>(r, c) = layers.steppable[static_cast<std::size_t>(r) * n + c] ? 1 : 0;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 4, CV_32S);
  if (count <= 1) return out;

  // Cells of every label, in row-major order (one pass over the grid).
  std::vector<std::vector<int>> members(static_cast<std::size_t>(count));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int l = labels.at<std::int32_t>(r, c);
      if (l > 0) members[static_cast<std::size_t>(l)].push_back(r * n + c);
    }
  const double res = layers.resolution;
  for (int l = 1; l < count; ++l) {
    std::vector<int>& m = members[static_cast<std::size_t>(l)];
    if (static_cast<int>(m.size()) < min_cells || m.empty()) continue;
    auto point = [&](int idx) {
      const int r = idx / n, c = idx % n;
      return Eigen::Vector3d(map.origin.x() + (c - n / 2) * res, map.origin.y() + (r - n / 2) * res,
                             static_cast<double>(map.height[static_cast<std::size_t>(idx)]));
    };
    PlaneSegment s;
    s.label = l;
    s.cell_count = static_cast<int>(m.size());
    for (int idx : m) s.centroid += point(idx);
    s.centroid /= static_cast<double>(m.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int idx : m) {
      const Eigen::Vector3d d = point(idx) - s.centroid;
      cov += d * d.transpose();
    }
    cov /= static_cast<double>(m.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // eigenvalues ascending
    const Eigen::Vector3d ev = es.eigenvalues();
    Eigen::Vector3d normal = es.eigenvectors().col(0);
    if (!(ev(1) > 1e-9 * std::max(ev(2), 1e-30))) {
      // Collinear cells: every plane through the line fits; take the most upward one.
      s.degenerate = true;
      const Eigen::Vector3d e0 = es.eigenvectors().col(0), e1 = es.eigenvectors().col(1);
      const Eigen::Vector3d up = e0 * e0.z() + e1 * e1.z();
      normal = up.norm() > 1e-12 ? up.normalized() : Eigen::Vector3d::UnitZ();
    }
    if (normal.z() < 0.0) normal = -normal;
    s.normal = normal;
    s.rms = std::sqrt(std::max(0.0, ev(0)));
    const int seg = static_cast<int>(out.planes.size());
    for (int idx : m) out.segment[static_cast<std::size_t>(idx)] = seg;
    s.cells = std::move(m);
    out.planes.push_back(std::move(s));
  }
  return out;
}

double SignedDistanceField::query(double x, double y, Eigen::Vector2d* gradient) const {
  if (gradient) gradient->setZero();
  if (size <= 0 || value.size() != static_cast<std::size_t>(size) * size || !(resolution > 0.0)) return 0.0;
  const double hi = size - 1;
  double u = (x - origin.x()) / resolution + size / 2;  // continuous col
  double v = (y - origin.y()) / resolution + size / 2;  // continuous row
  if (!(u >= 0.0)) u = 0.0;  // also catches NaN
  if (!(u <= hi)) u = hi;
  if (!(v >= 0.0)) v = 0.0;
  if (!(v <= hi)) v = hi;
  if (size == 1) return value[0];
  const int c0 = std::min(static_cast<int>(u), size - 2), r0 = std::min(static_cast<int>(v), size - 2);
  const double s = u - c0, t = v - r0;
  auto at = [&](int r, int c) { return static_cast<double>(value[static_cast<std::size_t>(r) * size + c]); };
  const double v00 = at(r0, c0), v01 = at(r0, c0 + 1), v10 = at(r0 + 1, c0), v11 = at(r0 + 1, c0 + 1);
  if (gradient) {
    gradient->x() = ((v01 - v00) * (1.0 - t) + (v11 - v10) * t) / resolution;
    gradient->y() = ((v10 - v00) * (1.0 - s) + (v11 - v01) * s) / resolution;
  }
  return (v00 * (1.0 - s) + v01 * s) * (1.0 - t) + (v10 * (1.0 - s) + v11 * s) * t;
}

}  // namespace terrace
