#include "engine/perception/perception_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace terrace {

namespace {

// Steps 2–4 of update() on a map state: every layer of a snapshot except counters and status.
std::shared_ptr<PerceptionSnapshot> analyse(const PerceptionConfig& c, const ElevationMapState& map, Time t, SplitLoop* split) {
  auto s = std::make_shared<PerceptionSnapshot>();
  s->stamp = t;
  s->grid = GridGeometry{c.map.size, c.map.resolution, map.origin};
  s->map = map;
  s->terrain = analyseTerrain(map, c.map.resolution, c.steppability, split);
  s->planes = segmentPlanes(s->terrain, map, c.planes, split);
  s->sdf = signedDistance(s->grid, s->planes.refined_steppable, c.sdf, split);
  s->obstacle_height = obstacleHeights(s->sdf, s->terrain.centre_height, c.sdf);
  s->nominal_height = c.nominal_height;
  return s;
}

std::uint32_t statusOf(const PerceptionSnapshot& s, Time stale_after) {
  using S = PerceptionStatus;
  const PerceptionCounters& k = s.counters;
  std::uint32_t st = 0;
  if (k.points_in - k.points_invalid == 0) st |= S::NO_POINTS;
  if (k.points_invalid > 0) st |= S::INVALID_POINTS;
  if (k.points_outside > 0) st |= S::POINTS_OUTSIDE_MAP;
  const std::int64_t last = *std::max_element(s.map.update_time.begin(), s.map.update_time.end());
  if (last < 0 || s.stamp - last > stale_after) st |= S::MAP_STALE;
  if (!s.sdf.any_free) st |= S::NO_STEPPABLE;
  if (s.planes.planes.empty()) st |= S::NO_PLANES;
  if (std::all_of(s.map.height.begin(), s.map.height.end(), [](float h) { return std::isnan(h); })) st |= S::MAP_EMPTY;
  return st;
}

}  // namespace

double PerceptionSnapshot::terrainHeight(double x, double y, Eigen::Vector2d* gradient, bool* observed) const {
  if (observed) {
    int r, c;
    *observed = grid.cellOf(x, y, r, c) && !std::isnan(map.height[static_cast<std::size_t>(r) * grid.size + c]);
  }
  return grid.interpolate(terrain.centre_height, x, y, gradient);
}

double PerceptionSnapshot::groundHeightUnder(const Eigen::Vector2d& foot) const {
  const int k = planeAt(foot.x(), foot.y());
  const double h = k >= 0 ? planes.planes[static_cast<std::size_t>(k)].heightAt(foot.x(), foot.y())
                     : std::numeric_limits<double>::quiet_NaN();
  return std::isfinite(h) ? h : terrainHeight(foot.x(), foot.y());
}

double PerceptionSnapshot::torsoReferenceHeight(const std::array<Eigen::Vector2d, 4>& feet) const {
  double sum = 0.0;
  for (const Eigen::Vector2d& f : feet) sum += groundHeightUnder(f);
  return 0.25 * sum + nominal_height;
}

PerceptionPipeline::PerceptionPipeline(const PerceptionConfig& c) : c_(c), map_(c.map) {
  if (c_.stale_after < 0 || !std::isfinite(c_.nominal_height))
    throw std::invalid_argument("PerceptionPipeline: stale_after must be >= 0 and nominal_height finite");
  // One analysis of the empty map, so that an invalid stage configuration throws here, not in update().
  analyse(c_, map_.state(), 0, nullptr);
}

std::shared_ptr<const PerceptionSnapshot> PerceptionPipeline::update(Time t, const Eigen::Vector2d& robot_xy,
                                                                     const std::vector<CloudView>& clouds,
                                                                     const Footprint* footprint) {
  map_.predict(t);
  map_.recenter(robot_xy.x(), robot_xy.y());
  const std::vector<std::int64_t>& updated = map_.state().update_time;
  if (footprint && std::all_of(updated.begin(), updated.end(), [](std::int64_t u) { return u < 0; }))
    map_.initialiseFootprint(t, footprint->centre, footprint->yaw, c_.footprint_half_length, c_.footprint_half_width,
                             footprint->ground, c_.footprint_variance);
  PerceptionCounters k;
  for (const CloudView& v : clouds) {
    if (!v.points_camera) continue;
    FuseCounts f;
    map_.fuse(t, v.world_T_camera, *v.points_camera, &f);
    k.points_in += static_cast<int>(v.points_camera->size());
    k.points_fused += f.fused;
    k.points_invalid += f.invalid;
    k.points_outside += f.outside;
    k.points_rejected += f.rejected;
  }
  std::shared_ptr<PerceptionSnapshot> s = analyse(c_, map_.state(), t, split_.split() ? &split_ : nullptr);
  s->counters = k;
  s->status = statusOf(*s, c_.stale_after);
  return s;
}

}  // namespace terrace
