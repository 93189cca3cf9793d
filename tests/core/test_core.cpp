// The logical clock, the bus's visibility rules, the seeded generators, the split loops and the
// snapshot archive.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "engine/core/archive.hpp"
#include "engine/core/engine.hpp"
#include "engine/core/latency_model.hpp"
#include "engine/core/rng.hpp"
#include "engine/core/worker.hpp"
#include "engine/msgs/terrace_msgs.pb.h"

using namespace terrace;

namespace {

struct Capture : RecordSink {
  struct Rec {
    TopicId id;
    Time log_time, publish_time;
    std::string bytes;
  };
  std::vector<Rec> recs;
  void declare(TopicId, const Topic&) override {}
  void record(TopicId id, Time lt, Time pt, const std::string& b) override { recs.push_back({id, lt, pt, b}); }
};

BaseCommand cmd(double h) {
  BaseCommand c;
  c.set_base_height(h);
  return c;
}

}  // namespace

TEST(Rng, SameSeedSameStreamDifferentSeedsDiffer) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.nextU64();
    EXPECT_EQ(x, b.nextU64());
    (void)c;
  }
  Rng d(42), e(43);
  int same = 0;
  for (int i = 0; i < 1000; ++i) same += d.nextU64() == e.nextU64();
  EXPECT_EQ(same, 0);
  EXPECT_NE(deriveSeed(1, "sensors/imu"), deriveSeed(1, "sensors/encoders"));
  EXPECT_NE(deriveSeed(1, "sensors/imu"), deriveSeed(2, "sensors/imu"));
  EXPECT_EQ(deriveSeed(7, "x"), deriveSeed(7, "x"));
}

TEST(Rng, UniformAndNormalHaveTheRightMoments) {
  Rng r(1);
  constexpr int n = 2000000;  // tolerances below are about 5 standard errors
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u, su2 += u * u;
    const double z = r.normal();
    sn += z, sn2 += z * z, sn4 += z * z * z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.001);
  EXPECT_NEAR(su2 / n - 0.25, 1.0 / 12, 0.0005);
  EXPECT_NEAR(sn / n, 0.0, 0.004);
  EXPECT_NEAR(sn2 / n, 1.0, 0.005);
  EXPECT_NEAR(sn4 / n, 3.0, 0.035);  // Gaussian kurtosis
}

TEST(Rng, SaveLoadContinuesTheStreamIncludingTheSpareNormal) {
  Rng r(9);
  r.normal();  // leaves a spare
  ArchiveWriter w;
  w(r);
  const double next = r.normal();
  const std::uint64_t bits = r.nextU64();
  Rng s(0);
  ArchiveReader in(w.bytes());
  in(s);
  EXPECT_EQ(s.normal(), next);
  EXPECT_EQ(s.nextU64(), bits);
}

TEST(Archive, TruncatedAndMismatchedSectionsAreReported) {
  ArchiveWriter w;
  w.tag("a");
  w.f64(1.5);
  ArchiveReader r(w.bytes());
  EXPECT_THROW(r.tag("b"), ArchiveError);
  ArchiveReader r2(std::string_view(w.bytes()).substr(0, w.bytes().size() - 3));
  r2.tag("a");
  EXPECT_THROW(r2.f64(), ArchiveError);
}

namespace {
enum class Mode { kA, kB };
struct Inner {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::vector<bool> flags;
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.p, s.flags);
  }
};
struct Outer {
  bool on = false;
  int count = 0;
  std::uint64_t big = 0;
  Mode mode = Mode::kA;
  double x = 0;
  std::string name;
  std::array<Inner, 2> legs;
  std::vector<Eigen::Matrix<double, 2, 1>> history;
  Eigen::MatrixXd m;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag("outer");
    a(s.on, s.count, s.big, s.mode, s.x, s.name, s.legs, s.history, s.m, s.q);
  }
};
}  // namespace

TEST(Archive, OneFieldListSavesAndLoadsNestedState) {
  Outer o;
  o.on = true, o.count = -7, o.big = 1ull << 63, o.mode = Mode::kB, o.x = -0.0, o.name = "lf";
  o.legs[1].p << 1, 2, 3;
  o.legs[1].flags = {true, false, true};
  o.history = {Eigen::Vector2d(4, 5), Eigen::Vector2d(6, std::nan(""))};
  o.m = Eigen::MatrixXd::Constant(2, 3, 0.25);
  o.q = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
  ArchiveWriter w;
  w(o);
  Outer l;
  ArchiveReader r(w.bytes());
  r(l);
  EXPECT_TRUE(r.atEnd());
  ArchiveWriter again;
  again(l);
  EXPECT_EQ(again.bytes(), w.bytes());  // bit for bit, NaN and -0 included
  EXPECT_EQ(l.count, -7);
  EXPECT_EQ(l.mode, Mode::kB);
  EXPECT_EQ(l.legs[1].flags, o.legs[1].flags);
  EXPECT_EQ(l.m.rows(), 2);
  EXPECT_EQ(l.q.x(), 0.5);
  // A corrupt length fails cleanly instead of allocating.
  std::string bad = w.bytes();
  ArchiveReader cut(std::string_view(bad).substr(0, bad.size() - 5));
  Outer c;
  EXPECT_THROW(cut(c), ArchiveError);
}

TEST(Bus, OutputBecomesVisibleAtStartPlusLatency) {
  Bus bus;
  Engine engine(bus);
  const TopicId t = bus.declare<BaseCommand>("/command/base");
  std::vector<std::pair<Time, double>> seen;
  // Producer at 100 Hz with 3 ms latency; consumer at 1 kHz after it.
  engine.addTask({"producer", 10 * kMillisecond, 0, 3 * kMillisecond},
                 [&](TaskContext& ctx) { ctx.publish(t, cmd(toSeconds(ctx.now()))); });
  engine.addTask({"consumer", kMillisecond}, [&](TaskContext& ctx) {
    const BaseCommand* c = ctx.bus().latest<BaseCommand>(t);
    seen.emplace_back(ctx.now(), c ? c->base_height() : -1.0);
  });
  engine.runUntil(25 * kMillisecond);
  ASSERT_EQ(seen.size(), 25u);
  EXPECT_EQ(seen[2].second, -1.0);   // t = 2 ms: nothing yet
  EXPECT_EQ(seen[3].second, 0.0);    // t = 3 ms: the 0 ms output
  EXPECT_EQ(seen[12].second, 0.0);   // t = 12 ms: the 10 ms output is still in flight
  EXPECT_EQ(seen[13].second, 0.01);  // t = 13 ms
  EXPECT_EQ(seen[24].second, 0.02);
}

TEST(Bus, KeepsTheNewestMessagesOfATopicWithHistoryThroughASnapshot) {
  Bus bus;
  const TopicId kept = bus.declare<BaseCommand>("/command/base");
  const TopicId plain = bus.declare<BaseCommand>("/command/other");
  bus.keepHistory(kept, 3);
  for (int i = 0; i < 5; ++i) {
    bus.publish(kept, cmd(0.1 * i), i * kMillisecond, i * kMillisecond);
    bus.publish(plain, cmd(0.1 * i), i * kMillisecond, i * kMillisecond);
  }
  bus.deliverUpTo(10 * kMillisecond);
  ASSERT_EQ(bus.historySize(kept), 3u);  // oldest first, the last is the latest
  EXPECT_EQ(bus.history<BaseCommand>(kept, 0)->base_height(), 0.2);
  EXPECT_EQ(bus.history<BaseCommand>(kept, 2)->base_height(), 0.4);
  EXPECT_EQ(bus.latest<BaseCommand>(kept)->base_height(), 0.4);
  EXPECT_EQ(bus.historySize(plain), 0u);
  ArchiveWriter w;
  w(bus);
  Bus copy;
  copy.declare<BaseCommand>("/command/base");
  copy.declare<BaseCommand>("/command/other");
  copy.keepHistory(kept, 3);
  ArchiveReader r(w.bytes());
  r(copy);
  ASSERT_EQ(copy.historySize(kept), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(copy.history<BaseCommand>(kept, i)->base_height(), bus.history<BaseCommand>(kept, i)->base_height());
  // A build that keeps less cannot take the snapshot.
  Bus shallow;
  shallow.declare<BaseCommand>("/command/base");
  shallow.declare<BaseCommand>("/command/other");
  shallow.keepHistory(kept, 2);
  ArchiveReader r2(w.bytes());
  EXPECT_THROW(r2(shallow), ArchiveError);
}

TEST(Bus, ZeroLatencyIsVisibleToLaterTasksOfTheSameInstantOnly) {
  Bus bus;
  Engine engine(bus);
  const TopicId t = bus.declare<BaseCommand>("/command/base");
  std::vector<double> before, after;
  engine.addTask({"reader_before", kMillisecond}, [&](TaskContext& ctx) {
    const auto* c = ctx.bus().latest<BaseCommand>(t);
    before.push_back(c ? c->base_height() : -1);
  });
  engine.addTask({"writer", kMillisecond}, [&](TaskContext& ctx) { ctx.publish(t, cmd(toSeconds(ctx.now()))); });
  engine.addTask({"reader_after", kMillisecond}, [&](TaskContext& ctx) {
    const auto* c = ctx.bus().latest<BaseCommand>(t);
    after.push_back(c ? c->base_height() : -1);
  });
  engine.runUntil(3 * kMillisecond);
  EXPECT_EQ(before, (std::vector<double>{-1, 0.0, 0.001}));
  EXPECT_EQ(after, (std::vector<double>{0.0, 0.001, 0.002}));
}

TEST(Bus, RecordsInDeliveryOrderWithLogAndPublishTimes) {
  Bus bus;
  Capture cap;
  Engine engine(bus);
  bus.setSink(&cap);
  const TopicId slow = bus.declare<BaseCommand>("/slow");
  const TopicId fast = bus.declare<BaseCommand>("/fast");
  engine.addTask({"slow", 10 * kMillisecond, 0, 5 * kMillisecond, true}, [&](TaskContext& ctx) { ctx.publish(slow, cmd(1)); });
  engine.addTask({"fast", 2 * kMillisecond}, [&](TaskContext& ctx) { ctx.publish(fast, cmd(2)); });
  engine.runUntil(10 * kMillisecond);
  // Log times never decrease, even though /slow was published before /fast messages.
  for (std::size_t i = 1; i < cap.recs.size(); ++i) EXPECT_LE(cap.recs[i - 1].log_time, cap.recs[i].log_time);
  int slow_count = 0;
  for (const auto& r : cap.recs)
    if (r.id == slow) {
      ++slow_count;
      EXPECT_EQ(r.log_time, 5 * kMillisecond);
      EXPECT_EQ(r.publish_time, 0);
    }
  EXPECT_EQ(slow_count, 1);
  // The task event of "slow" is recorded at its start.
  EXPECT_EQ(cap.recs.front().id, bus.find("/engine/task_events"));
  EXPECT_EQ(cap.recs.front().log_time, 0);
}

TEST(Engine, SaveLoadResumesReleasesAndMessagesInFlight) {
  const auto build = [](Bus& bus, Engine& engine, std::vector<std::pair<Time, double>>& seen) {
    const TopicId t = bus.declare<BaseCommand>("/c");
    engine.addTask({"p", 7 * kMillisecond, kMillisecond, 4 * kMillisecond},
                   [t](TaskContext& ctx) { ctx.publish(t, cmd(toSeconds(ctx.now()))); });
    engine.addTask({"r", 3 * kMillisecond}, [t, &seen](TaskContext& ctx) {
      const auto* c = ctx.bus().latest<BaseCommand>(t);
      seen.emplace_back(ctx.now(), c ? c->base_height() : -1);
    });
  };
  Bus b1;
  Engine e1(b1);
  std::vector<std::pair<Time, double>> s1;
  build(b1, e1, s1);
  e1.runUntil(50 * kMillisecond);

  Bus b2;
  Engine e2(b2);
  std::vector<std::pair<Time, double>> s2;
  build(b2, e2, s2);
  e2.runUntil(23 * kMillisecond);  // a message is in flight (published at 22 ms, visible at 26 ms)
  ArchiveWriter w;
  w(e2, b2);
  Bus b3;
  Engine e3(b3);
  std::vector<std::pair<Time, double>> s3 = s2;
  build(b3, e3, s3);
  ArchiveReader r(w.bytes());
  r(e3, b3);
  e3.runUntil(50 * kMillisecond);
  EXPECT_EQ(s1, s3);
}

namespace {

// A stack in miniature: a 1 kHz world task, a concurrent 100 Hz planner with
// state of its own and 4 ms latency (one release made late beyond its period,
// one with no latency), a plain task publishing at the planner's visible time
// and start, and a reader of the planner's output.
struct Pipeline {
  Bus bus;
  Capture cap;
  Engine engine{bus};
  TopicId a = bus.declare<BaseCommand>("/a"), s1 = bus.declare<BaseCommand>("/s1"), s2 = bus.declare<BaseCommand>("/s2"),
          same = bus.declare<BaseCommand>("/same");
  double planner_state = 0.0;
  std::vector<double> seen;
  explicit Pipeline(bool concurrent) {
    bus.setSink(&cap);
    engine.setConcurrency(concurrent);
    engine.addTask({"world", kMillisecond}, [this](TaskContext& ctx) { ctx.publish(a, cmd(toSeconds(ctx.now()))); });
    engine.addConcurrentTask({"planner", 10 * kMillisecond, 0, 4 * kMillisecond, true}, [this](TaskContext& ctx) -> Engine::TaskFn {
      const double input = ctx.bus().latest<BaseCommand>(a)->base_height();
      return [this, input](TaskContext& out) {
        volatile double x = 0.0;  // long enough for the clock to run on meanwhile
        for (int i = 0; i < 200000; ++i) x = x + 1e-9 * i;
        planner_state = 0.5 * planner_state + input;
        out.publish(s1, cmd(planner_state));
        out.publish(s2, cmd(-planner_state));
      };
    });
    engine.addTask({"same", 10 * kMillisecond, 0, 4 * kMillisecond}, [this](TaskContext& ctx) { ctx.publish(same, cmd(1)); });
    engine.addTask({"reader", kMillisecond}, [this](TaskContext& ctx) {
      const BaseCommand* c = ctx.bus().latest<BaseCommand>(s1);
      seen.push_back(c ? c->base_height() : -1.0);
    });
    engine.setReleaseHook([](const TaskSpec&, Time t, TaskRelease& r) {
      if (t == 30 * kMillisecond) r.latency = 15 * kMillisecond;  // still in flight at the next release
      if (t == 60 * kMillisecond) r.latency = 0;                  // runs in place
    });
  }
};

bool sameRecords(const Capture& x, const Capture& y) {
  if (x.recs.size() != y.recs.size()) return false;
  for (std::size_t i = 0; i < x.recs.size(); ++i)
    if (x.recs[i].id != y.recs[i].id || x.recs[i].log_time != y.recs[i].log_time || x.recs[i].publish_time != y.recs[i].publish_time ||
        x.recs[i].bytes != y.recs[i].bytes)
      return false;
  return true;
}

}  // namespace

TEST(Engine, AConcurrentTaskGivesTheInPlaceRecordBitForBit) {
  Pipeline serial(false), concurrent(true);
  serial.engine.runUntil(100 * kMillisecond);
  concurrent.engine.runUntil(100 * kMillisecond);
  ASSERT_EQ(serial.seen.size(), 100u);
  EXPECT_EQ(serial.seen, concurrent.seen);
  EXPECT_TRUE(sameRecords(serial.cap, concurrent.cap));
  // The planner's output is visible at release + 4 ms, not before; the late
  // 30 ms release's at 45 ms. The 40 ms release came while it was in flight:
  // skipped (an overrun), so nothing new at 44 ms; the 50 ms release runs.
  EXPECT_EQ(concurrent.seen[3], -1.0);
  EXPECT_EQ(concurrent.seen[4], 0.0);
  EXPECT_EQ(concurrent.seen[34], concurrent.seen[24]);
  EXPECT_EQ(concurrent.seen[44], concurrent.seen[43]);
  EXPECT_NE(concurrent.seen[45], concurrent.seen[44]);
  EXPECT_NE(concurrent.seen[54], concurrent.seen[53]);
  EXPECT_EQ(concurrent.engine.overruns(1), 1u);
  EXPECT_EQ(serial.engine.overruns(1), 1u);
  // Where /s1, /s2 and /same share visible and start time, they are recorded in task order.
  std::vector<TopicId> at14;
  for (const Capture::Rec& r : concurrent.cap.recs)
    if (r.log_time == 14 * kMillisecond && r.publish_time == 10 * kMillisecond) at14.push_back(r.id);
  EXPECT_EQ(at14, (std::vector<TopicId>{concurrent.s1, concurrent.s2, concurrent.same}));
}

TEST(Engine, ASnapshotCarriesTheStagedOutputOfWorkInFlight) {
  Pipeline whole(true);
  whole.engine.runUntil(100 * kMillisecond);
  Pipeline first(true);
  first.engine.runUntil(32 * kMillisecond);  // the 30 ms release in flight until 45 ms
  ArchiveWriter w;
  w(first.engine, first.bus);
  w.f64(first.planner_state);
  Pipeline second(true);
  ArchiveReader r(w.bytes());
  r(second.engine, second.bus);
  second.planner_state = r.f64();
  second.seen = first.seen;
  second.cap.recs = first.cap.recs;
  second.engine.runUntil(100 * kMillisecond);
  EXPECT_EQ(second.seen, whole.seen);
  EXPECT_TRUE(sameRecords(second.cap, whole.cap));
}

TEST(Engine, AConcurrentTasksErrorsReachTheCaller) {
  for (const bool read_bus : {false, true}) {
    Bus bus;
    Engine engine(bus);
    const TopicId t = bus.declare<BaseCommand>("/t");
    engine.addConcurrentTask({"w", 10 * kMillisecond, 0, 2 * kMillisecond}, [&, read_bus](TaskContext&) -> Engine::TaskFn {
      return [&, read_bus](TaskContext& out) {
        if (read_bus) out.bus().latest<BaseCommand>(t);  // the work has no bus: a logic error
        throw std::runtime_error("planner failed");
      };
    });
    EXPECT_ANY_THROW(engine.runUntil(5 * kMillisecond)) << "read_bus " << read_bus;
  }
}

TEST(SplitLoop, EveryIndexRunsOnceAndTheLowestFailureIsTheOneRethrown) {
  for (const bool split : {false, true}) {
    SplitLoop loop(split);
    // Jobs of very unequal cost: each index's slot written once, by whichever thread took it.
    const auto work = [](int i) {
      double x = i;
      for (int k = 0; k < (i % 5 == 0 ? 20000 : 10); ++k) x = std::sqrt(x + k);
      return x;
    };
    std::vector<int> runs(37, 0);
    std::vector<double> value(37, 0.0);
    loop.runEach(37, [&](int i) {
      ++runs[static_cast<std::size_t>(i)];
      value[static_cast<std::size_t>(i)] = work(i);
    });
    for (int i = 0; i < 37; ++i) {
      EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << "split " << split << " index " << i;
      EXPECT_EQ(value[static_cast<std::size_t>(i)], work(i)) << "split " << split << " index " << i;
    }
    // Indices 3 and 4 fail: 3's error is the one the caller sees, as with one thread, whichever
    // thread ran which; no index past a failure starts once it is known (at most the ones in hand).
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::atomic<int> started{0};
      try {
        loop.runEach(1000, [&](int i) {
          ++started;
          if (i == 3 || i == 4) throw std::runtime_error("job " + std::to_string(i));
        });
        ADD_FAILURE() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "job 3") << "split " << split;
      }
      EXPECT_LT(started.load(), 1000) << "split " << split;
    }
  }
}

// The seed's example (§67.9): a 30 ms solve released at 100 Hz runs at 33 Hz,
// each start's task event counting the two releases skipped before it.
TEST(Engine, AnOverrunSkipsTheReleasesThatComeWhileTheWorkIsInFlight) {
  Bus bus;
  Capture cap;
  bus.setSink(&cap);
  Engine engine(bus);
  std::vector<Time> starts;
  engine.addTask({"mpc", 10 * kMillisecond, 0, 30 * kMillisecond, true}, [&](TaskContext& ctx) { starts.push_back(ctx.now()); });
  engine.runUntil(kSecond);
  ASSERT_EQ(starts.size(), 34u);  // 0, 30, ..., 990 ms
  for (std::size_t i = 0; i < starts.size(); ++i) EXPECT_EQ(starts[i], static_cast<Time>(i) * 30 * kMillisecond);
  EXPECT_EQ(engine.overruns(0), 66u);
  std::vector<std::uint32_t> skips;
  for (const Capture::Rec& r : cap.recs) {
    TaskEvent ev;
    if (r.id == bus.find("/engine/task_events") && ev.ParseFromString(r.bytes)) skips.push_back(ev.overrun_skips());
  }
  ASSERT_EQ(skips.size(), 34u);
  EXPECT_EQ(skips.front(), 0u);
  for (std::size_t i = 1; i < skips.size(); ++i) EXPECT_EQ(skips[i], 2u) << "start " << i;
}

TEST(LatencyModel, DrawsAreAFunctionOfTheStreamAndTheReleaseAlone) {
  const LatencyModel m = LatencyModel::uniform(5 * kMillisecond, 10 * kMillisecond);
  std::vector<Time> a, b;
  Time lo = kSecond, hi = 0;
  double sum = 0.0;
  for (std::uint64_t r = 0; r < 4000; ++r) {
    a.push_back(m.draw(42, r));
    b.push_back(m.draw(43, r));
    lo = std::min(lo, a.back()), hi = std::max(hi, a.back());
    sum += toSeconds(a.back());
  }
  EXPECT_EQ(m.draw(42, 17), a[17]);  // no state: the same release draws the same latency
  EXPECT_NE(a, b);                   // another stream, other draws
  EXPECT_GE(lo, 5 * kMillisecond);
  EXPECT_LE(hi, 10 * kMillisecond);
  EXPECT_LT(lo, 5100 * kMicrosecond);  // the range is covered
  EXPECT_GT(hi, 9900 * kMicrosecond);
  EXPECT_NEAR(sum / 4000.0, 7.5e-3, 0.1e-3);
  EXPECT_EQ(LatencyModel(7 * kMillisecond).draw(1, 2), 7 * kMillisecond);
}

TEST(LatencyModel, QuantilesInterpolateLinearlyAndBadKnotsAreRefused) {
  const LatencyModel m({{0.0, 1 * kMillisecond}, {0.5, 2 * kMillisecond}, {1.0, 10 * kMillisecond}});
  EXPECT_EQ(m.at(0.0), 1 * kMillisecond);
  EXPECT_EQ(m.at(0.25), 1500 * kMicrosecond);
  EXPECT_EQ(m.at(0.5), 2 * kMillisecond);
  EXPECT_EQ(m.at(0.75), 6 * kMillisecond);
  EXPECT_EQ(m.at(1.0), 10 * kMillisecond);
  EXPECT_EQ(m.max(), 10 * kMillisecond);
  const auto refused = [](std::vector<std::pair<double, Time>> k, const std::string& why) {
    try {
      LatencyModel{std::move(k)};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(why) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused({{0.1, 1}, {1.0, 2}}, "first quantile's p must be 0"));
  EXPECT_TRUE(refused({{0.0, 1}, {0.9, 2}}, "last quantile's p must be 1"));
  EXPECT_TRUE(refused({{0.0, 1}, {0.5, 3}, {0.5, 4}, {1.0, 5}}, "p must rise"));
  EXPECT_TRUE(refused({{0.0, 3}, {1.0, 2}}, "must not fall"));
  EXPECT_TRUE(refused({}, "without quantiles"));
}
