#include "engine/harness/perception_task.hpp"

#include <xxhash.h>

#include <cstring>

#include "engine/core/archive.hpp"
#include "engine/estimation/state_estimator.hpp"

namespace terrace {
namespace {
constexpr double kFootRadius = 0.03;  // [m] the estimate's feet are the foot spheres' centres
}

const std::array<MapLayer, 11> kMapLayers = {{
    {"elevation", "m, NaN = unobserved"},
    {"variance", "m^2"},
    {"update_age", "s since the cell's last update, NaN = never"},
    {"slope", "deg"},
    {"roughness", "m"},
    {"step_height", "m"},
    {"sdf", "m, > 0 free"},
    {"obstacle_height", "m, obstacles raised by the vertical margin"},
    {"segment", "plane index, -1 = none"},
    {"steppable", "0/1 before plane refinement"},
    {"refined_steppable", "0/1 cells of a kept plane"},
}};

PerceptionConfig perceptionConfig(const PerceptionSpec& spec) {
  PerceptionConfig c;
  c.steppability.max_slope_deg = spec.max_slope_deg;
  c.steppability.max_roughness = spec.max_roughness;
  c.steppability.max_step = spec.max_step_height;
  c.sdf.vertical_margin = spec.sdf_vertical_margin;
  c.sdf.dilation_cells = spec.sdf_dilation_cells;
  c.sdf.smoothing_sigma_cells = spec.sdf_smoothing_sigma;
  c.nominal_height = spec.nominal_height;
  c.stale_after = fromSeconds(spec.stale_after_s);
  return c;
}

foxglove::Grid mapGrid(const PerceptionSnapshot& s) {
  using Field = foxglove::PackedElementField;
  foxglove::Grid g;
  g.mutable_timestamp()->set_seconds(s.stamp / kSecond);
  g.mutable_timestamp()->set_nanos(static_cast<std::int32_t>(s.stamp % kSecond));
  g.set_frame_id("world");
  const GridGeometry& grid = s.grid;
  const Eigen::Vector2d corner = grid.cellCenter(0, 0) - Eigen::Vector2d::Constant(0.5 * grid.resolution);
  g.mutable_pose()->mutable_position()->set_x(corner.x());
  g.mutable_pose()->mutable_position()->set_y(corner.y());
  g.mutable_pose()->mutable_position()->set_z(0.0);
  g.mutable_pose()->mutable_orientation()->set_w(1.0);
  g.set_column_count(static_cast<std::uint32_t>(grid.size));
  g.mutable_cell_size()->set_x(grid.resolution);
  g.mutable_cell_size()->set_y(grid.resolution);
  // Eight float32 layers, the segment as int32, two uint8 masks (kMapLayers order).
  std::uint32_t offset = 0;
  for (std::size_t i = 0; i < kMapLayers.size(); ++i) {
    Field* f = g.add_fields();
    f->set_name(kMapLayers[i].name);
    f->set_offset(offset);
    const bool mask = i >= 9, segment = i == 8;
    f->set_type(mask ? Field::UINT8 : segment ? Field::INT32 : Field::FLOAT32);
    offset += mask ? 1 : 4;
  }
  const std::uint32_t stride = offset;
  g.set_cell_stride(stride);
  g.set_row_stride(stride * static_cast<std::uint32_t>(grid.size));
  std::string data(grid.cells() * stride, '\0');
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    const std::int64_t updated = s.map.update_time[c];
    const float floats[8] = {s.map.height[c],
                             s.map.variance[c],
                             updated < 0 ? nan : static_cast<float>(static_cast<double>(s.stamp - updated) * 1e-9),
                             s.terrain.slope_deg[c],
                             s.terrain.roughness[c],
                             s.terrain.step_height[c],
                             s.sdf.value[c],
                             s.obstacle_height[c]};
    char* cell = data.data() + c * stride;
    std::memcpy(cell, floats, sizeof floats);  // little-endian, as the schema requires
    const std::int32_t segment = s.planes.segment[c];
    std::memcpy(cell + 32, &segment, 4);
    cell[36] = static_cast<char>(s.terrain.steppable[c]);
    cell[37] = static_cast<char>(s.planes.refined_steppable[c]);
  }
  g.set_data(std::move(data));
  return g;
}

foxglove::SceneUpdate planeScene(const PerceptionSnapshot& s) {
  foxglove::SceneUpdate u;
  const auto stamp = [&](google::protobuf::Timestamp* ts) {
    ts->set_seconds(s.stamp / kSecond);
    ts->set_nanos(static_cast<std::int32_t>(s.stamp % kSecond));
  };
  foxglove::SceneEntityDeletion* del = u.add_deletions();
  stamp(del->mutable_timestamp());
  del->set_type(foxglove::SceneEntityDeletion::ALL);
  const auto colour = [](foxglove::Color* c, double r, double g, double b) {
    c->set_r(r), c->set_g(g), c->set_b(b), c->set_a(1.0);
  };
  for (std::size_t i = 0; i < s.planes.planes.size(); ++i) {
    const PlaneSegment& p = s.planes.planes[i];
    foxglove::SceneEntity* e = u.add_entities();
    stamp(e->mutable_timestamp());
    e->set_frame_id("world");
    e->set_id("plane/" + std::to_string(i));
    const auto meta = [&](const char* k, const std::string& v) {
      foxglove::KeyValuePair* kv = e->add_metadata();
      kv->set_key(k), kv->set_value(v);
    };
    meta("cells", std::to_string(p.cell_count));
    meta("rms_m", std::to_string(p.rms));
    meta("regions", std::to_string(p.polygons.size()));
    // Loops drawn 5 mm above the plane so the map grid does not hide them.
    const auto loop = [&](const std::vector<Eigen::Vector2d>& xy, double r, double g, double b) {
      foxglove::LinePrimitive* l = e->add_lines();
      l->set_type(foxglove::LinePrimitive::LINE_LOOP);
      l->mutable_pose()->mutable_orientation()->set_w(1.0);
      l->set_thickness(2.0);
      l->set_scale_invariant(true);
      colour(l->mutable_color(), r, g, b);
      for (const Eigen::Vector2d& v : xy) {
        const double z = p.heightAt(v.x(), v.y());
        foxglove::Point3* q = l->add_points();
        q->set_x(v.x()), q->set_y(v.y()), q->set_z((std::isfinite(z) ? z : p.centroid.z()) + 0.005);
      }
    };
    loop(p.boundary, 0.1, 0.9, 0.2);
    for (const ConvexPolygon& poly : p.polygons) loop(poly.vertices, 0.1, 0.7, 1.0);
    // The normal: an arrow from the centroid (identity orientation points along +x).
    foxglove::ArrowPrimitive* a = e->add_arrows();
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), p.normal);
    a->mutable_pose()->mutable_position()->set_x(p.centroid.x());
    a->mutable_pose()->mutable_position()->set_y(p.centroid.y());
    a->mutable_pose()->mutable_position()->set_z(p.centroid.z());
    a->mutable_pose()->mutable_orientation()->set_x(q.x());
    a->mutable_pose()->mutable_orientation()->set_y(q.y());
    a->mutable_pose()->mutable_orientation()->set_z(q.z());
    a->mutable_pose()->mutable_orientation()->set_w(q.w());
    a->set_shaft_length(0.12);
    a->set_shaft_diameter(0.01);
    a->set_head_length(0.04);
    a->set_head_diameter(0.025);
    colour(a->mutable_color(), 1.0, 0.6, 0.1);
  }
  return u;
}

TerrainMap terrainMessage(const PerceptionSnapshot& s) {
  TerrainMap m;
  m.set_stamp_ns(s.stamp);
  m.set_status(s.status);
  m.set_size(s.grid.size);
  m.set_resolution(s.grid.resolution);
  m.add_origin(s.grid.origin.x());
  m.add_origin(s.grid.origin.y());
  m.mutable_height()->Add(s.terrain.centre_height.begin(), s.terrain.centre_height.end());
  m.mutable_obstacle_height()->Add(s.obstacle_height.begin(), s.obstacle_height.end());
  m.mutable_sdf()->Add(s.sdf.value.begin(), s.sdf.value.end());
  for (std::size_t i = 0; i < s.planes.planes.size(); ++i) {
    const PlaneSegment& p = s.planes.planes[i];
    for (const ConvexPolygon& poly : p.polygons) {
      TerrainRegion* r = m.add_regions();
      r->set_plane(static_cast<std::int32_t>(i));
      for (int k = 0; k < 3; ++k) r->add_normal(p.normal[k]);
      r->set_offset(p.offset);
      for (const Eigen::Vector2d& v : poly.vertices) r->add_vertices(v.x()), r->add_vertices(v.y());
    }
  }
  m.set_nominal_height(s.nominal_height);
  return m;
}

std::vector<std::string> perceptionFlagNames(std::uint32_t status) {
  static const std::pair<std::uint32_t, const char*> names[] = {
      {PerceptionStatus::NO_POINTS, "no_points"},       {PerceptionStatus::INVALID_POINTS, "invalid_points"},
      {PerceptionStatus::POINTS_OUTSIDE_MAP, "points_outside_map"}, {PerceptionStatus::MAP_STALE, "map_stale"},
      {PerceptionStatus::NO_STEPPABLE, "no_steppable"}, {PerceptionStatus::NO_PLANES, "no_planes"},
      {PerceptionStatus::MAP_EMPTY, "map_empty"}};
  std::vector<std::string> out;
  for (const auto& [bit, name] : names)
    if (status & bit) out.push_back(name);
  return out;
}

PerceptionTask::PerceptionTask(const RobotModel& model, const PerceptionSpec& spec, const PerceptionTopics& topics)
    : model_(model),
      mounts_(cameraMounts(spec)),
      topics_(topics),
      pipeline_(perceptionConfig(spec)),
      map_every_(spec.map_every),
      last_image_(mounts_.size(), -1),
      depth_(mounts_.size()),
      points_(mounts_.size()) {}

namespace {

Eigen::Vector3d basePosition(const EstimatedState& e) {
  return {e.base_position(0), e.base_position(1), e.base_position(2)};
}
Eigen::Quaterniond baseOrientation(const EstimatedState& e) {
  return Eigen::Quaterniond(e.base_orientation(0), e.base_orientation(1), e.base_orientation(2), e.base_orientation(3)).normalized();
}
Eigen::Isometry3d transform(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  T.linear() = q.toRotationMatrix();
  return T;
}

}  // namespace

bool PerceptionTask::pose(const Bus& bus, Eigen::Isometry3d& T, std::array<Eigen::Vector2d, 4>& feet,
                          std::array<double, 4>& feet_z) const {
  EstimatedState from_truth;
  const EstimatedState* e = nullptr;
  if (topics_.pose_is_estimate) {
    e = bus.latest<EstimatedState>(topics_.pose);
  } else if (const GroundTruth* g = bus.latest<GroundTruth>(topics_.pose);
             g && g->base_position_size() == 3 && g->base_orientation_size() == 4 && g->joint_position_size() == kNumJoints &&
             g->base_angular_velocity_size() == 3 && g->base_linear_velocity_size() == 3 && g->foot_contact_size() == 4) {
    from_truth = estimateFromGroundTruth(model_, 0, *g);
    e = &from_truth;
  }
  if (!e || e->base_position_size() != 3 || e->base_orientation_size() != 4 || e->foot_position_size() != 12) return false;
  T = transform(basePosition(*e), baseOrientation(*e));
  for (int leg = 0; leg < 4; ++leg) {
    feet[leg] = Eigen::Vector2d(e->foot_position(3 * leg), e->foot_position(3 * leg + 1));
    feet_z[leg] = e->foot_position(3 * leg + 2);
  }
  return true;
}

Eigen::Isometry3d estimatedPoseAt(const Bus& bus, TopicId estimate, Time stamp, const Eigen::Isometry3d& fallback) {
  const std::size_t n = bus.historySize(estimate);
  const auto valid = [](const EstimatedState* e) { return e->base_position_size() == 3 && e->base_orientation_size() == 4; };
  // The newest kept estimate at or before the stamp, and the one after it.
  const EstimatedState* before = nullptr;
  const EstimatedState* after = nullptr;
  for (std::size_t i = n; i-- > 0;) {
    const EstimatedState* e = bus.history<EstimatedState>(estimate, i);
    if (!valid(e)) continue;
    if (e->stamp_ns() <= stamp) {
      before = e;
      break;
    }
    after = e;
  }
  if (!before && !after) return fallback;
  if (!before) return transform(basePosition(*after), baseOrientation(*after));
  if (!after || before->stamp_ns() == stamp) return transform(basePosition(*before), baseOrientation(*before));
  const double a = static_cast<double>(stamp - before->stamp_ns()) / static_cast<double>(after->stamp_ns() - before->stamp_ns());
  const Eigen::Vector3d p0 = basePosition(*before);
  return transform(p0 + a * (basePosition(*after) - p0), baseOrientation(*before).slerp(a, baseOrientation(*after)));
}

void PerceptionTask::run(TaskContext& ctx) { prepare(ctx)(ctx); }

Engine::TaskFn PerceptionTask::prepare(TaskContext& ctx) {
  const Bus& bus = ctx.bus();
  Eigen::Isometry3d world_T_base;
  std::array<Eigen::Vector2d, 4> feet;
  std::array<double, 4> feet_z;
  if (!pose(bus, world_T_base, feet, feet_z)) return [](TaskContext&) {};  // no pose yet: nothing to place points with
  // The map lives in the localization's map frame: everything placed in it goes through map_T_odom.
  const LocalizationFrame* lf = topics_.map_frame ? bus.latest<LocalizationFrame>(topics_.map_frame) : nullptr;
  const bool moved = lf && lf->translation_size() == 3 &&
                     (lf->translation(0) != 0.0 || lf->translation(1) != 0.0 || lf->translation(2) != 0.0 || lf->yaw() != 0.0);
  std::array<double, 4> map_frame{};  // x, y, z, yaw of the map frame in odometry
  Eigen::Isometry3d map_T_odom = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d odom_T_base = world_T_base;
  if (moved) {
    map_frame = {lf->translation(0), lf->translation(1), lf->translation(2), lf->yaw()};
    Eigen::Isometry3d odom_T_map = Eigen::Isometry3d::Identity();
    odom_T_map.translation() = Eigen::Vector3d(lf->translation(0), lf->translation(1), lf->translation(2));
    odom_T_map.linear() = Eigen::AngleAxisd(lf->yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    map_T_odom = odom_T_map.inverse();
    world_T_base = map_T_odom * world_T_base;
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d f = map_T_odom * Eigen::Vector3d(feet[leg].x(), feet[leg].y(), feet_z[leg]);
      feet[leg] = f.head<2>();
      feet_z[leg] = f.z();
    }
  }

  // The new images, decoded here (the work has no bus), each with the pose it was captured from.
  std::vector<std::pair<std::size_t, Eigen::Isometry3d>> fresh;
  Images images;
  for (std::size_t i = 0; i < mounts_.size(); ++i) {
    const foxglove::RawImage* img = bus.latest<foxglove::RawImage>(topics_.depth[i]);
    if (!img) continue;
    const Time stamp = img->timestamp().seconds() * kSecond + img->timestamp().nanos();
    if (stamp <= last_image_[i]) continue;
    last_image_[i] = stamp;
    std::string why;
    if (!depthFromMessage(*img, mounts_[i], depth_[i], why)) {
      ++images.rejected;
      if (images.problem.empty()) images.problem = mounts_[i].topic + ": " + why;
      continue;
    }
    // At the image's capture time (ground truth has no stamps: the newest).
    const Eigen::Isometry3d at = topics_.pose_is_estimate ? (moved ? map_T_odom * estimatedPoseAt(bus, topics_.pose, stamp, odom_T_base)
                                                                   : estimatedPoseAt(bus, topics_.pose, stamp, odom_T_base))
                                                          : world_T_base;
    fresh.emplace_back(i, at);
    ++images.used;
  }
  return [this, world_T_base, feet, feet_z, moved, map_frame, fresh = std::move(fresh), images = std::move(images)](TaskContext& out) {
    std::vector<CloudView> clouds;
    for (const auto& [i, at] : fresh) {
      depthPointCloud(mounts_[i].intrinsics, depth_[i], points_[i]);
      clouds.push_back({at * mounts_[i].base_T_camera, &points_[i]});
    }
    update(out, world_T_base, feet, feet_z, clouds, images, moved ? &map_frame : nullptr);
  };
}

void PerceptionTask::update(TaskContext& ctx, const Eigen::Isometry3d& world_T_base, const std::array<Eigen::Vector2d, 4>& feet,
                            const std::array<double, 4>& feet_z, const std::vector<CloudView>& clouds, const Images& images,
                            const std::array<double, 4>* map_frame) {
  // The footprint at the estimated feet's mean height less the foot radius.
  Footprint fp;
  fp.centre = world_T_base.translation().head<2>();
  const Eigen::Vector3d heading = world_T_base.linear().col(0);
  fp.yaw = std::atan2(heading.y(), heading.x());
  fp.ground = 0.25 * (feet_z[0] + feet_z[1] + feet_z[2] + feet_z[3]) - kFootRadius;
  const std::shared_ptr<const PerceptionSnapshot> snap =
      pipeline_.update(ctx.now(), world_T_base.translation().head<2>(), clouds, &fp);

  const foxglove::Grid grid = mapGrid(*snap);
  const XXH128_hash_t h = XXH3_128bits(grid.data().data(), grid.data().size());
  PerceptionOutput msg;
  msg.set_stamp_ns(snap->stamp);
  msg.set_status(snap->status);
  for (const std::string& f : perceptionFlagNames(snap->status)) msg.add_flags(f);
  msg.set_points_in(static_cast<std::uint32_t>(snap->counters.points_in));
  msg.set_points_fused(static_cast<std::uint32_t>(snap->counters.points_fused));
  msg.set_points_invalid(static_cast<std::uint32_t>(snap->counters.points_invalid));
  msg.set_points_outside(static_cast<std::uint32_t>(snap->counters.points_outside));
  msg.set_points_rejected(static_cast<std::uint32_t>(snap->counters.points_rejected));
  std::uint32_t observed = 0, steppable = 0;
  for (std::size_t c = 0; c < snap->grid.cells(); ++c) {
    observed += std::isfinite(snap->map.height[c]);
    steppable += snap->planes.refined_steppable[c];
  }
  msg.set_observed_cells(observed);
  msg.set_steppable_cells(steppable);
  msg.set_any_free(snap->sdf.any_free);
  msg.set_torso_reference_height(snap->torsoReferenceHeight(feet));
  for (const PlaneSegment& p : snap->planes.planes) {
    PlaneRegion* r = msg.add_planes();
    r->set_label(p.label);
    r->set_cell_count(static_cast<std::uint32_t>(p.cell_count));
    for (int i = 0; i < 3; ++i) r->add_normal(p.normal[i]), r->add_centroid(p.centroid[i]);
    r->set_rms(p.rms);
    for (const Eigen::Vector2d& v : p.boundary) r->add_boundary(v.x()), r->add_boundary(v.y());
    for (const ConvexPolygon& poly : p.polygons) {
      ConvexRegion* c = r->add_regions();
      for (Eigen::Index row = 0; row < poly.A.rows(); ++row) {
        c->add_a(poly.A(row, 0));
        c->add_a(poly.A(row, 1));
        c->add_b(poly.b(row));
      }
    }
  }
  msg.add_map_origin(snap->grid.origin.x());
  msg.add_map_origin(snap->grid.origin.y());
  msg.set_layers_hash_high(h.high64);
  msg.set_layers_hash_low(h.low64);
  msg.set_images_used(images.used);
  msg.set_images_rejected(images.rejected);
  msg.set_problem(images.problem);
  if (updates_++ % static_cast<std::uint64_t>(map_every_) == 0) ctx.publish(topics_.map, grid);
  ctx.publish(topics_.planes, planeScene(*snap));
  ctx.publish(topics_.snapshot, msg);
  if (topics_.terrain) {
    TerrainMap t = terrainMessage(*snap);
    if (map_frame)
      for (double v : *map_frame) t.add_map_frame(v);
    ctx.publish(topics_.terrain, t);
  }
}


}  // namespace terrace
