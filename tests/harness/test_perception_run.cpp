// The perception task inside a closed-loop run (issue 4): depth cameras on the
// trunk → elevation map with the ESTIMATED pose → steppability, planes, SDF, at
// 20 Hz, published at start + latency; and its answers to bad input.
#include <gtest/gtest.h>

#include <set>
#include <xxhash.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/harness/perception_task.hpp"
#include "engine/harness/simulation.hpp"
#include "engine/robot/robot_model.hpp"

using namespace terrace;

namespace {

std::string scenarioPath(const char* name) { return std::string(TERRACE_SOURCE_DIR) + "/scenarios/" + name; }

struct Recorded {
  Time log_time, publish_time;
  std::string bytes;
};
struct CaptureSink : RecordSink {
  std::map<std::string, std::vector<Recorded>> by_topic;
  std::vector<std::string> names;
  void declare(TopicId id, const Topic& t) override {
    if (names.size() < id) names.resize(id);
    names[id - 1] = t.name;
  }
  void record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) override {
    by_topic[names[id - 1]].push_back({log_time, publish_time, bytes});
  }
};

// Runs a scenario for `duration` and returns what was recorded.
CaptureSink runScenario(const Scenario& s, Time duration) {
  const RobotModel model = loadRobotModel(s.robot);
  Simulation sim(s, model);
  CaptureSink sink;
  sim.bus().setSink(&sink);
  sim.runUntil(duration);
  return sink;
}

foxglove::Grid grid(const Recorded& r) {
  foxglove::Grid g;
  EXPECT_TRUE(g.ParseFromString(r.bytes));
  return g;
}

float layer(const foxglove::Grid& g, int field, std::size_t cell) {
  float v;
  std::memcpy(&v, g.data().data() + cell * g.cell_stride() + g.fields(field).offset(), 4);
  return v;
}

}  // namespace

TEST(PerceptionRun, PublishesWholeUpdatesAtTwentyHertzAfterTheModelledLatency) {
  const Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  const CaptureSink c = runScenario(s, fromSeconds(1.0));
  const auto& snaps = c.by_topic.at("/perception/snapshot");
  const auto& maps = c.by_topic.at("/perception/map");
  ASSERT_EQ(snaps.size(), 20u) << "seed=" << s.seed;  // 0, 50, .., 950 ms
  ASSERT_EQ(maps.size(), 5u);                         // every map_every = 4th
  EXPECT_EQ(c.by_topic.at("/sensors/depth/front").size(), 20u);
  // Released 8 ms after each frame (the point cloud's longest latency), visible after a latency
  // drawn from the seed's measured range (elevation map 10-15 ms + analysis 5-8 ms), not a constant.
  std::set<Time> latencies;
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    EXPECT_EQ(snaps[i].publish_time, 8 * kMillisecond + static_cast<Time>(i) * 50 * kMillisecond);
    const Time latency = snaps[i].log_time - snaps[i].publish_time;
    EXPECT_GE(latency, 15 * kMillisecond);
    EXPECT_LE(latency, 23 * kMillisecond);
    latencies.insert(latency);
  }
  EXPECT_GT(latencies.size(), 10u);
  // The planes for Foxglove: every update replaces the scene, one entity per
  // plane with its boundary and each convex region as a loop.
  const auto& scenes = c.by_topic.at("/perception/planes");
  ASSERT_EQ(scenes.size(), snaps.size());
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    foxglove::SceneUpdate u;
    PerceptionOutput out;
    ASSERT_TRUE(u.ParseFromString(scenes[i].bytes) && out.ParseFromString(snaps[i].bytes));
    EXPECT_EQ(scenes[i].log_time, snaps[i].log_time);
    ASSERT_EQ(u.deletions_size(), 1);
    EXPECT_EQ(u.deletions(0).type(), foxglove::SceneEntityDeletion::ALL);
    ASSERT_EQ(u.entities_size(), out.planes_size());
    for (int p = 0; p < out.planes_size(); ++p) {
      const foxglove::SceneEntity& e = u.entities(p);
      ASSERT_EQ(e.lines_size(), 1 + out.planes(p).regions_size());
      EXPECT_EQ(e.lines(0).points_size() * 2, out.planes(p).boundary_size());
      EXPECT_EQ(e.arrows_size(), 1);
    }
  }
  // The grid of update 4k is the one the snapshot's layer hash describes; the
  // pair shares start and visible time.
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const Recorded& snap = snaps[4 * k];
    EXPECT_EQ(maps[k].publish_time, snap.publish_time);
    EXPECT_EQ(maps[k].log_time, snap.log_time);
    PerceptionOutput out;
    ASSERT_TRUE(out.ParseFromString(snap.bytes));
    const foxglove::Grid g = grid(maps[k]);
    const XXH128_hash_t h = XXH3_128bits(g.data().data(), g.data().size());
    EXPECT_EQ(out.layers_hash_high(), h.high64);
    EXPECT_EQ(out.layers_hash_low(), h.low64);
    EXPECT_EQ(g.fields_size(), static_cast<int>(kMapLayers.size()));
    EXPECT_EQ(g.column_count(), 100u);
    EXPECT_EQ(g.data().size(), 100u * g.row_stride());
  }
}

TEST(PerceptionRun, MapsTheStepFromNoisyCamerasWithTheEstimatedPose) {
  const Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  const CaptureSink c = runScenario(s, fromSeconds(2.0));
  const foxglove::Grid g = grid(c.by_topic.at("/perception/map").back());
  PerceptionOutput out;
  ASSERT_TRUE(out.ParseFromString(c.by_topic.at("/perception/snapshot").back().bytes));
  EXPECT_EQ(out.status() & ~PerceptionStatus::POINTS_OUTSIDE_MAP, 0u) << out.DebugString();
  EXPECT_EQ(out.images_used(), 2u);
  EXPECT_TRUE(out.any_free());
  EXPECT_NEAR(out.torso_reference_height(), 0.48, 0.01);  // standing on the ground plane

  const TerrainModel terrain(s.terrain);
  const double res = g.cell_size().x(), x0 = g.pose().position().x(), y0 = g.pose().position().y();
  int observed = 0, checked = 0, edge_non_steppable = 0, top_steppable = 0;
  double worst = 0;
  for (std::size_t cell = 0; cell < 100 * 100; ++cell) {
    const int row = static_cast<int>(cell / 100), col = static_cast<int>(cell % 100);
    const double x = x0 + (col + 0.5) * res, y = y0 + (row + 0.5) * res;
    const float h = layer(g, 0, cell);
    if (std::isnan(h)) continue;
    ++observed;
    const bool refined = g.data()[cell * g.cell_stride() + g.fields(10).offset()] != 0;
    // Heights within 1 cm where observed, away from the step's edge (the cell
    // straddling x = 0.8 holds a mix of both levels).
    if (std::fabs(x - 0.8) > res) {
      worst = std::max(worst, std::fabs(h - terrain.heightAt(x, y)));
      ++checked;
    }
    if (std::fabs(x - 0.8) <= 1.5 * res && std::fabs(y) < 1.0) edge_non_steppable += !refined;
    if (x > 0.8 + 2 * res && x < 1.6 && std::fabs(y) < 0.5) top_steppable += refined;
  }
  std::printf("[ perception run ] observed %d cells, worst height error %.4f m over %d cells\n", observed, worst, checked);
  EXPECT_GT(observed, 2000);
  EXPECT_LT(worst, 0.01) << "seed=" << s.seed;
  EXPECT_GT(edge_non_steppable, 20);  // the edge band is marked along the seen part of the step
  EXPECT_GT(top_steppable, 100);      // the top is steppable
}

TEST(PerceptionRun, CameraLookingAtTheSkyIsALoggedStatusNotACrash) {
  Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  s.perception.cameras.resize(1);
  s.perception.cameras[0].rpy_deg = {0, -80, 0};  // straight up
  const CaptureSink c = runScenario(s, fromSeconds(0.5));
  const auto& snaps = c.by_topic.at("/perception/snapshot");
  ASSERT_EQ(snaps.size(), 10u);
  for (const Recorded& r : snaps) {
    PerceptionOutput out;
    ASSERT_TRUE(out.ParseFromString(r.bytes));
    // Nothing seen: the map holds only the footprint filled at the first update
    // (1.0 m x 0.6 m of 4 cm cells, ≤ 375), one plane under the robot.
    EXPECT_TRUE(out.status() & PerceptionStatus::NO_POINTS);
    EXPECT_FALSE(out.status() & PerceptionStatus::MAP_EMPTY);
    EXPECT_EQ(out.points_fused(), 0u);
    EXPECT_GT(out.observed_cells(), 300u);
    EXPECT_LE(out.observed_cells(), 375u);
    EXPECT_LE(out.planes_size(), 1);
    EXPECT_TRUE(std::isfinite(out.torso_reference_height()));
  }
}

TEST(PerceptionRun, ImagesAreFusedWithThePoseAtTheirCaptureTime) {
  // Estimates every 2.5 ms of a trunk moving at 1 m/s along x and turning at
  // 1 rad/s; the pose at a stamp between two of them is interpolated, at a
  // kept stamp exact, outside the kept ones the nearest end.
  const Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  Bus bus;
  const StackTopics t = declareStackInternalTopics(bus, s, declareStackTopics(bus, s));
  ASSERT_EQ(bus.historySize(t.estimate), 0u);
  for (int i = 0; i < 400; ++i) {
    const Time stamp = i * 2500 * kMicrosecond;
    EstimatedState e;
    e.set_stamp_ns(stamp);
    const double x = toSeconds(stamp), yaw = toSeconds(stamp);
    for (double v : {x, 0.0, 0.48}) e.add_base_position(v);
    for (double v : {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)}) e.add_base_orientation(v);
    bus.publish(t.estimate, e, stamp, stamp);
  }
  bus.deliverUpTo(kSecond);
  ASSERT_EQ(bus.historySize(t.estimate), kPoseHistoryDepth);  // the newest 0.5 s
  const Eigen::Isometry3d fallback = Eigen::Isometry3d::Identity();
  const auto yawOf = [](const Eigen::Isometry3d& T) { return std::atan2(T(1, 0), T(0, 0)); };
  const Eigen::Isometry3d between = estimatedPoseAt(bus, t.estimate, 901250 * kMicrosecond, fallback);
  EXPECT_NEAR(between.translation().x(), 0.90125, 1e-12);
  EXPECT_NEAR(yawOf(between), 0.90125, 1e-9);
  const Eigen::Isometry3d exact = estimatedPoseAt(bus, t.estimate, 800 * kMillisecond, fallback);
  EXPECT_EQ(exact.translation().x(), 0.8);
  const Eigen::Isometry3d before = estimatedPoseAt(bus, t.estimate, 100 * kMillisecond, fallback);
  EXPECT_EQ(before.translation().x(), 0.5);  // the oldest kept
  const Eigen::Isometry3d after = estimatedPoseAt(bus, t.estimate, 2 * kSecond, fallback);
  EXPECT_NEAR(after.translation().x(), 0.9975, 1e-12);  // the newest
  // The fusion-time pose would be 0.1 m and 0.1 rad off an image 100 ms old.
  EXPECT_GT(after.translation().x() - estimatedPoseAt(bus, t.estimate, 897500 * kMicrosecond, fallback).translation().x(), 0.099);
}

TEST(PerceptionRun, MalformedDepthImageIsRejectedAndNamed) {
  // The task on its own bus: a pose, then an image of the wrong size.
  const Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  const RobotModel model = loadRobotModel(s.robot);
  Bus bus;
  const StackTopics t = declareStackTopics(bus, s);
  PerceptionTopics pt;
  pt.depth = t.depth;
  pt.pose = t.estimate;
  pt.map = t.perception_map;
  pt.planes = t.perception_planes;
  pt.snapshot = t.perception_output;
  PerceptionTask task(model, s.perception, pt);
  EstimatedState e;
  for (double v : {0.0, 0.0, 0.48}) e.add_base_position(v);
  for (double v : {1.0, 0.0, 0.0, 0.0}) e.add_base_orientation(v);
  for (int i = 0; i < 12; ++i) e.add_foot_position(i % 3 == 2 ? 0.0 : 0.2);
  bus.publish(t.estimate, e, 0, 0);
  const std::vector<CameraMount> mounts = cameraMounts(s.perception);
  foxglove::RawImage bad = depthImageMessage(mounts[0], 0, std::vector<float>(10, 1.0f));
  bad.set_width(5);
  bad.set_height(2);
  bus.publish(t.depth[0], bad, 0, 0);
  foxglove::RawImage wrong_encoding = depthImageMessage(mounts[1], 0, std::vector<float>(64 * 48, 1.0f));
  wrong_encoding.set_encoding("32FC1");
  bus.publish(t.depth[1], wrong_encoding, 0, 0);
  bus.deliverUpTo(0);
  TaskContext ctx(bus, 0, 25 * kMillisecond);
  task.run(ctx);
  bus.deliverUpTo(25 * kMillisecond);
  const PerceptionOutput* out = bus.latest<PerceptionOutput>(t.perception_output);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->images_used(), 0u);
  EXPECT_EQ(out->images_rejected(), 2u);
  EXPECT_NE(out->problem().find("/sensors/depth/front: size 5x2 (expected 212x120)"), std::string::npos) << out->problem();
  EXPECT_TRUE(out->status() & PerceptionStatus::NO_POINTS);
  // The same images are not fused (or rejected) twice.
  TaskContext later(bus, 50 * kMillisecond, 75 * kMillisecond);
  task.run(later);
  bus.deliverUpTo(75 * kMillisecond);
  EXPECT_EQ(bus.latest<PerceptionOutput>(t.perception_output)->images_rejected(), 0u);
}

TEST(PerceptionRun, MapFollowsATrottingRobotOnItsEstimatedPose) {
  // trot_flat with the perceive scenarios' cameras: the map recentres as the
  // robot walks 0.5 m/s, and flat ground stays flat (99 % of the cells within
  // 1 cm) although the points are placed with the estimate (drift, bounce and all).
  Scenario s = loadScenario(scenarioPath("trot_flat.yaml"));
  s.perception = loadScenario(scenarioPath("perceive_step.yaml")).perception;
  s.perception.map_every = 1;
  const CaptureSink c = runScenario(s, fromSeconds(4.0));
  const auto& maps = c.by_topic.at("/perception/map");
  ASSERT_EQ(maps.size(), 80u);
  const foxglove::Grid first = grid(maps.front()), last = grid(maps.back());
  const double moved = last.pose().position().x() - first.pose().position().x();
  EXPECT_GT(moved, 1.0) << "seed=" << s.seed;  // trotting from 1 s on at 0.5 m/s (the grid moves in whole cells)
  int observed = 0;
  double worst = 0;
  std::vector<double> err;
  for (std::size_t cell = 0; cell < 100 * 100; ++cell) {
    const float h = layer(last, 0, cell);
    if (std::isnan(h)) continue;
    ++observed;
    err.push_back(std::fabs(h));
    worst = std::max(worst, static_cast<double>(std::fabs(h)));
  }
  std::sort(err.begin(), err.end());
  ASSERT_GT(observed, 2000);
  const double p50 = err[err.size() / 2], p99 = err[err.size() * 99 / 100];
  std::printf("[ perception run ] trotting: map moved %.2f m, %d cells observed, |height| median %.4f p99 %.4f worst %.4f m\n",
              moved, observed, p50, p99, worst);
  // The estimate's own error (a few mm of height and pitch while trotting) is
  // in every point, on top of σ = 0.002 z² per point at up to ~2.5 m.
  EXPECT_LT(p99, 0.01) << "seed=" << s.seed;
  EXPECT_LT(worst, 0.02) << "seed=" << s.seed;
  PerceptionOutput out;
  ASSERT_TRUE(out.ParseFromString(c.by_topic.at("/perception/snapshot").back().bytes));
  EXPECT_NEAR(out.torso_reference_height(), 0.48, 0.01);
}

TEST(PerceptionRun, WithoutAnEstimatorTheMapUsesTheSimulatorsPose) {
  // The standing controller has no estimator: perception reads /sim/ground_truth.
  Scenario s = loadScenario(scenarioPath("perceive_step.yaml"));
  s.controller = ControllerConfig{};  // type stand
  s.controller.stand_up_duration = 0.5;
  const CaptureSink c = runScenario(s, fromSeconds(1.0));
  const auto& snaps = c.by_topic.at("/perception/snapshot");
  ASSERT_EQ(snaps.size(), 20u) << "seed=" << s.seed;
  PerceptionOutput out;
  ASSERT_TRUE(out.ParseFromString(snaps.back().bytes));
  EXPECT_EQ(out.images_used(), 2u);
  EXPECT_GT(out.observed_cells(), 2000u);
  EXPECT_NEAR(out.torso_reference_height(), 0.48, 0.01);
  const foxglove::Grid g = grid(c.by_topic.at("/perception/map").back());
  const TerrainModel terrain(s.terrain);
  double worst = 0;
  for (std::size_t cell = 0; cell < 100 * 100; ++cell) {
    const float h = layer(g, 0, cell);
    const double x = g.pose().position().x() + (cell % 100 + 0.5) * 0.04, y = g.pose().position().y() + (cell / 100 + 0.5) * 0.04;
    if (!std::isnan(h) && std::fabs(x - 0.8) > 0.04) worst = std::max(worst, std::fabs(h - terrain.heightAt(x, y)));
  }
  EXPECT_LT(worst, 0.01) << "seed=" << s.seed;
}
