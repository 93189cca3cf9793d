#include "engine/perception/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "engine/perception/opencv_util.hpp"

namespace terrace {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int squareSide(std::size_t n) {
  const int s = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  if (s <= 0 || static_cast<std::size_t>(s) * static_cast<std::size_t>(s) != n)
    throw std::invalid_argument("terrain analysis: grid is not a non-empty square");
  return s;
}

// One observed cell of a window: its point centroid relative to the window's centre cell, and its height.
struct WindowPoint {
  double x, y, z;
};

struct PlaneFit {
  bool determined = false;
  double a = 0.0, b = 0.0, slope_deg = 0.0, rms = 0.0;
};

// λ_min = half_trace − hypot(u, v) ≥ threshold, with std::hypot only near the threshold: the naive
// √(u² + v²) is within a few ulps of hypot (≤ 1 ulp off the exact value), so when it decides the
// test with a margin of 1e-9 relative, hypot decides it the same way (fl(half_trace − h) is monotone in h).
bool spreadAtLeast(double half_trace, double u, double v, double threshold) {
  const double q = std::sqrt(u * u + v * v);
  if (q > 1e-100 && q < 1e100) {  // u², v² neither overflow nor lose relative precision
    if (half_trace - q * (1.0 + 1e-9) >= threshold) return true;
    if (!(half_trace - q * (1.0 - 1e-9) >= threshold)) return false;
  }
  return half_trace - std::hypot(u, v) >= threshold;
}

// Least-squares plane z = a·x + b·y + c through the window points (see the header);
// min_spread2 = (res/4)².
PlaneFit fitPlane(const WindowPoint* pts, std::size_t count, double min_spread2) {
  PlaneFit f;
  const double m = static_cast<double>(count);
  if (count < 3) return f;
  const WindowPoint* const end = pts + count;
  double mx = 0.0, my = 0.0, mz = 0.0;
  for (const WindowPoint* p = pts; p != end; ++p) {
    mx += p->x;
    my += p->y;
    mz += p->z;
  }
  mx /= m;
  my /= m;
  mz /= m;
  double sxx = 0.0, sxy = 0.0, syy = 0.0, sxz = 0.0, syz = 0.0;
  for (const WindowPoint* p = pts; p != end; ++p) {
    const double dx = p->x - mx, dy = p->y - my, dz = p->z - mz;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
    sxz += dx * dz;
    syz += dy * dz;
  }
  // Smallest eigenvalue of the x-y covariance: the spread across the thinnest direction.
  const double half_trace = 0.5 * (sxx + syy) / m, half_diff = 0.5 * (sxx - syy) / m;
  if (!spreadAtLeast(half_trace, half_diff, sxy / m, min_spread2)) return f;
  const double det = sxx * syy - sxy * sxy;
  const double a = (syy * sxz - sxy * syz) / det, b = (sxx * syz - sxy * sxz) / det;
  double ss = 0.0;
  for (const WindowPoint* p = pts; p != end; ++p) {
    const double r = (p->z - mz) - a * (p->x - mx) - b * (p->y - my);
    ss += r * r;
  }
  f.determined = true;
  f.a = a;
  f.b = b;
  f.slope_deg = std::atan(std::hypot(a, b)) * 180.0 / M_PI;
  f.rms = std::sqrt(ss / m);
  return f;
}

// Steppable cells' heights moved from their point centroid to their centre along the local plane.
std::vector<float> centreHeights(const ElevationMapState& map, const TerrainLayers& L) {
  std::vector<float> h = map.height;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (L.steppable[i]) {
      const Eigen::Vector2d o = map.centroidOffset(i);
      h[i] = static_cast<float>(h[i] - (L.gradient_x[i] * o.x() + L.gradient_y[i] * o.y()));
    }
  return h;
}

// Heights of unobserved cells from the nearest observed cell (see TerrainLayers::centre_height).
std::vector<float> fillUnobserved(const std::vector<float>& height, int n) {
  std::vector<float> filled = height;
  std::size_t observed = 0;
  for (float h : height) observed += std::isnan(h) ? 0 : 1;
  if (observed == height.size()) return filled;
  if (observed == 0) {
    std::fill(filled.begin(), filled.end(), 0.0f);
    return filled;
  }
  ensureOpenCvSingleThreaded();
  cv::Mat unobserved(n, n, CV_8UC1);  // distanceTransform measures to the zero (observed) pixels
  for (int i = 0; i < n * n; ++i) unobserved.data[i] = std::isnan(height[static_cast<std::size_t>(i)]) ? 255 : 0;
  cv::Mat dist, labels;
  cv::distanceTransform(unobserved, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Every observed pixel carries its own label; map label -> height without assuming a numbering.
  const std::int32_t* lab = labels.ptr<std::int32_t>(0);
  std::int32_t max_label = 0;
  for (int i = 0; i < n * n; ++i) max_label = std::max(max_label, lab[i]);
  std::vector<float> by_label(static_cast<std::size_t>(max_label) + 1, 0.0f);
  for (int i = 0; i < n * n; ++i)
    if (!unobserved.data[i]) by_label[static_cast<std::size_t>(lab[i])] = height[static_cast<std::size_t>(i)];
  for (int i = 0; i < n * n; ++i)
    if (unobserved.data[i]) filled[static_cast<std::size_t>(i)] = by_label[static_cast<std::size_t>(lab[i])];
  return filled;
}

void checkMask(const GridGeometry& grid, std::size_t mask_size, const SdfConfig& c, const char* who) {
  if (grid.size <= 0 || !(grid.resolution > 0.0) || mask_size != grid.cells())
    throw std::invalid_argument(std::string(who) + ": layer does not match the grid");
  if (c.dilation_cells < 0 || !(c.smoothing_sigma_cells >= 0.0) || !std::isfinite(c.smoothing_sigma_cells))
    throw std::invalid_argument(std::string(who) + ": bad SdfConfig");
}

// The inflation disc: cells whose centre is within `k` cells of the kernel centre.
cv::Mat discKernel(int k) {
  cv::Mat kernel(2 * k + 1, 2 * k + 1, CV_8UC1);
  for (int r = -k; r <= k; ++r)
    for (int c = -k; c <= k; ++c) kernel.at<std::uint8_t>(r + k, c + k) = (r * r + c * c <= k * k) ? 1 : 0;
  return kernel;
}

}  // namespace

TerrainLayers analyseTerrain(const ElevationMapState& map, double resolution, const SteppabilityConfig& c, SplitLoop* rows) {
  if (!(resolution > 0.0)) throw std::invalid_argument("analyseTerrain: resolution must be > 0");
  if (c.window < 3 || c.window % 2 == 0) throw std::invalid_argument("analyseTerrain: window must be odd and >= 3");
  const int n = squareSide(map.height.size());
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  if (map.offset_y.size() != map.offset_x.size() || (!map.offset_x.empty() && map.offset_x.size() != cells))
    throw std::invalid_argument("analyseTerrain: offset layers do not match the height layer");
  const int half = c.window / 2;

  TerrainLayers L;
  L.size = n;
  L.resolution = resolution;
  L.slope_deg.assign(cells, kNaN);
  L.roughness.assign(cells, kNaN);
  L.step_height.assign(cells, kNaN);
  L.gradient_x.assign(cells, kNaN);
  L.gradient_y.assign(cells, kNaN);
  L.steppable.assign(cells, 0);

  const double min_spread = 0.25 * resolution;
  const double min_spread2 = min_spread * min_spread;
  const float* const height = map.height.data();
  const float* const ox = map.offset_x.empty() ? nullptr : map.offset_x.data();
  const float* const oy = map.offset_x.empty() ? nullptr : map.offset_y.data();
  // Each cell's fit reads the map and writes that cell only.
  const auto cellsOfRows = [&](int row_begin, int row_end) {
    std::vector<WindowPoint> pts(static_cast<std::size_t>(c.window) * c.window);
    for (int r = row_begin; r < row_end; ++r)
      for (int col = 0; col < n; ++col) {
        const std::size_t idx = static_cast<std::size_t>(r) * n + col;
        if (std::isnan(height[idx])) continue;
        // The observed cells of the window, in (row, col) order.
        std::size_t count = 0;
        double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
        const int c0 = std::max(0, col - half), c1 = std::min(n - 1, col + half);
        for (int rr = std::max(0, r - half); rr <= std::min(n - 1, r + half); ++rr) {
          const double dy = (rr - r) * resolution;
          for (int cc = c0; cc <= c1; ++cc) {
            const std::size_t j = static_cast<std::size_t>(rr) * n + cc;
            const double h = height[j];
            if (std::isnan(h)) continue;
            pts[count++] = {(cc - col) * resolution + (ox ? ox[j] : 0.0), dy + (oy ? oy[j] : 0.0), h};
            hmin = std::min(hmin, h);
            hmax = std::max(hmax, h);
          }
        }
        const double step = hmax - hmin;
        L.step_height[idx] = static_cast<float>(step);
        const PlaneFit fit = fitPlane(pts.data(), count, min_spread2);
        if (!fit.determined) continue;
        L.slope_deg[idx] = static_cast<float>(fit.slope_deg);
        L.roughness[idx] = static_cast<float>(fit.rms);
        L.gradient_x[idx] = static_cast<float>(fit.a);
        L.gradient_y[idx] = static_cast<float>(fit.b);
        L.steppable[idx] = (fit.slope_deg <= c.max_slope_deg && fit.rms <= c.max_roughness && step <= c.max_step) ? 1 : 0;
      }
  };
  if (rows) rows->run(n, cellsOfRows);
  else cellsOfRows(0, n);
  L.centre_height = fillUnobserved(centreHeights(map, L), n);
  return L;
}

SignedDistanceField signedDistance(const GridGeometry& grid, const std::vector<std::uint8_t>& steppable,
                                   const SdfConfig& c, SplitLoop* split) {
  checkMask(grid, steppable.size(), c, "signedDistance");
  const int n = grid.size;
  const std::size_t cells = grid.cells();
  SignedDistanceField f;
  f.grid = grid;
  f.value.assign(cells, 0.0f);
  f.obstacle.assign(cells, 0);

  ensureOpenCvSingleThreaded();
  cv::Mat obstacle(n, n, CV_8UC1);
  for (std::size_t i = 0; i < cells; ++i) obstacle.data[i] = steppable[i] ? 0 : 255;
  if (c.dilation_cells > 0)
    cv::dilate(obstacle, obstacle, discKernel(c.dilation_cells), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
               cv::Scalar::all(0));
  std::size_t free_count = 0;
  for (std::size_t i = 0; i < cells; ++i) {
    f.obstacle[i] = obstacle.data[i] ? 1 : 0;
    free_count += obstacle.data[i] ? 0 : 1;
  }
  f.any_free = free_count > 0;
  const double bound = n * std::sqrt(2.0) * grid.resolution;
  if (free_count == 0 || free_count == cells) {  // constant: smoothing would change nothing
    std::fill(f.value.begin(), f.value.end(), static_cast<float>(free_count == 0 ? -bound : bound));
    return f;
  }
  cv::Mat free_mask;
  cv::bitwise_not(obstacle, free_mask);
  // distanceTransform: per non-zero pixel, the distance to the nearest zero pixel.
  cv::Mat to_obstacle, to_free;
  const auto transforms = [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
      cv::distanceTransform(i == 0 ? free_mask : obstacle, i == 0 ? to_obstacle : to_free, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  };
  if (split) split->run(2, transforms);
  else transforms(0, 2);
  cv::Mat field(n, n, CV_32F);
  for (std::size_t i = 0; i < cells; ++i) {
    const double v = (static_cast<double>(to_obstacle.ptr<float>(0)[i]) - to_free.ptr<float>(0)[i]) * grid.resolution;
    field.ptr<float>(0)[i] = static_cast<float>(std::clamp(v, -bound, bound));
  }
  if (c.smoothing_sigma_cells > 0.0)
    cv::GaussianBlur(field, field, cv::Size(0, 0), c.smoothing_sigma_cells, c.smoothing_sigma_cells,
                     cv::BORDER_REPLICATE);
  std::copy(field.ptr<float>(0), field.ptr<float>(0) + cells, f.value.begin());
  return f;
}

std::vector<float> obstacleHeights(const SignedDistanceField& sdf, const std::vector<float>& centre_height,
                                   const SdfConfig& c) {
  const GridGeometry& grid = sdf.grid;
  checkMask(grid, sdf.obstacle.size(), c, "obstacleHeights");
  if (centre_height.size() != grid.cells()) throw std::invalid_argument("obstacleHeights: height layer does not match");
  const int n = grid.size;
  ensureOpenCvSingleThreaded();
  cv::Mat highest(n, n, CV_32F);
  std::copy(centre_height.begin(), centre_height.end(), highest.ptr<float>(0));
  cv::dilate(highest, highest, discKernel(c.dilation_cells), cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  std::vector<float> out = centre_height;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (sdf.obstacle[i]) out[i] = static_cast<float>(static_cast<double>(highest.ptr<float>(0)[i]) + c.vertical_margin);
  return out;
}

}  // namespace terrace
