#include "fault_injection/fault_injector.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <stdexcept>

#include "engine/core/archive.hpp"
#include "engine/core/rng.hpp"
#include "engine/msgs/foxglove/RawImage.pb.h"
#include "fault_injection/fault_types.hpp"

namespace terrace {

DriveFaults::DriveFaults() {
  torque_scale.fill(1.0);
  torque_limit.fill(std::numeric_limits<double>::infinity());
}

// One fault of the plan. The injector keeps the window and the events; a type
// overrides the hooks it acts through and, if it keeps state, saveState/loadState.
class Fault {
 public:
  Fault(const FaultSpec& spec, std::size_t index, std::uint64_t seed)
      : spec_(spec), index_(index), rng_(deriveSeed(seed, "fault/" + std::to_string(index) + "/" + spec.type)) {}
  virtual ~Fault() = default;

  const FaultSpec& spec() const { return spec_; }
  FaultActivity activity() const { return {altered_count_, first_altered_}; }
  bool activeAt(Time t) const { return t >= spec_.start && t < spec_.start + spec_.duration; }

  // Hooks, called while active (observe() on every message, active or not).
  virtual void world(FaultEffects&) {}
  virtual void observe(const std::string&, const google::protobuf::Message&) {}
  // False: not this fault's message. Else sets `keep` (false drops it).
  virtual bool message(const std::string&, google::protobuf::Message&, Time /*now*/, Time& /*visible*/, bool& /*keep*/) { return false; }
  virtual bool release(const std::string&, TaskRelease&) { return false; }
  virtual bool drive(DriveFaults&) { return false; }

  // An event for a start or end at t.
  void track(Time t, std::vector<FaultEvent>& events) {
    const bool on = activeAt(t);
    if (on != active_) {
      active_ = on;
      events.push_back(event(on ? "start" : "end", t));
    }
  }
  // A sample the fault changed: the first one is the fault's onset as the
  // stack can see it (t_f of a detection requirement).
  void altered(Time t) {
    if (altered_count_++ == 0) first_altered_ = t;
  }

  // The injector's part of the state, then the type's own (WithState).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a.tag(s.spec_.type);
    a(s.active_, s.altered_count_, s.first_altered_, s.rng_);
    s.state(a);
  }

 protected:
  virtual void state(ArchiveWriter&) const {}
  virtual void state(ArchiveReader&) {}
  Rng& rng() { return rng_; }

 private:
  FaultEvent event(const char* phase, Time t) const {
    FaultEvent ev;
    ev.set_index(static_cast<std::uint32_t>(index_));
    ev.set_type(spec_.type);
    ev.set_target(spec_.target);
    ev.set_phase(phase);
    ev.set_time_ns(t);
    return ev;
  }
  FaultSpec spec_;
  std::size_t index_;
  Rng rng_;
  bool active_ = false;
  std::uint64_t altered_count_ = 0;
  Time first_altered_ = -1;
};

namespace {

// A type with state of its own lists it once, in T::own(a, s).
template <class T>
struct WithState : Fault {
  using Fault::Fault;
  void state(ArchiveWriter& a) const override { T::own(a, static_cast<const T&>(*this)); }
  void state(ArchiveReader& a) override { T::own(a, static_cast<T&>(*this)); }
};

// The joints a target names, in the robot model's order (legs LF, RF, LH, RH × HAA, HFE, KFE).
std::vector<int> jointsOf(const std::string& target) {
  static const char* legs[] = {"LF", "RF", "LH", "RH"};
  static const char* joints[] = {"HAA", "HFE", "KFE"};
  std::vector<int> out;
  for (int l = 0; l < 4; ++l)
    for (int j = 0; j < 3; ++j)
      if (target == "all" || target == std::string(legs[l]) + "_" + joints[j]) out.push_back(3 * l + j);
  return out;
}

std::vector<int> legsOf(const std::string& target) {
  static const char* legs[] = {"LF", "RF", "LH", "RH"};
  std::vector<int> out;
  for (int l = 0; l < 4; ++l)
    if (target == "all" || target == legs[l]) out.push_back(l);
  return out;
}

constexpr const char* kImu = "/sensors/imu";
constexpr const char* kJoints = "/sensors/joint_state";
constexpr const char* kContacts = "/sensors/foot_contact";

// A depth image of a camera the target names ("all" or its frame id).
foxglove::RawImage* targetImage(const std::string& target, google::protobuf::Message& m) {
  auto* img = dynamic_cast<foxglove::RawImage*>(&m);
  return img && (target == "all" || target == "cameras" || img->frame_id() == target) ? img : nullptr;
}

// 16UC1 millimetres, 0 = invalid.
void forEachPixel(foxglove::RawImage& img, const std::function<std::uint16_t(std::size_t, std::uint16_t)>& f) {
  std::string& data = *img.mutable_data();
  for (std::size_t i = 0; i + 1 < data.size(); i += 2) {
    std::uint16_t v;
    std::memcpy(&v, data.data() + i, 2);
    const std::uint16_t w = f(i / 2, v);
    std::memcpy(data.data() + i, &w, 2);
  }
}

struct Push : Fault {
  using Fault::Fault;
  void world(FaultEffects& fx) override {
    for (int k = 0; k < 3; ++k) fx.base_force[k] += spec().param("force", k);
  }
};

struct CameraDropout : Fault {
  using Fault::Fault;
  bool message(const std::string&, google::protobuf::Message& m, Time, Time&, bool& keep) override {
    if (!targetImage(spec().target, m)) return false;
    keep = false;
    return true;
  }
};

struct DepthNoise : Fault {
  using Fault::Fault;
  bool message(const std::string&, google::protobuf::Message& m, Time, Time&, bool&) override {
    foxglove::RawImage* img = targetImage(spec().target, m);
    if (!img) return false;
    const double k = spec().param("stddev_per_m2");
    forEachPixel(*img, [&](std::size_t, std::uint16_t v) -> std::uint16_t {
      if (v == 0) return 0;
      const double z = v * 1e-3;
      const double noise = rng().normal(0.0, k * z * z);
      return static_cast<std::uint16_t>(std::clamp(std::lround((z + noise) * 1000.0), 1L, 65535L));
    });
    return true;
  }
};

struct SunlightHoles : Fault {
  using Fault::Fault;
  bool message(const std::string&, google::protobuf::Message& m, Time, Time&, bool&) override {
    foxglove::RawImage* img = targetImage(spec().target, m);
    if (!img) return false;
    const int W = static_cast<int>(img->width()), H = static_cast<int>(img->height());
    const int n = static_cast<int>(spec().param("patches"));
    const double r = spec().param("radius_px");
    std::vector<std::array<double, 2>> centres;
    for (int i = 0; i < n; ++i) {
      const double cx = rng().uniform(0.0, W);
      const double cy = rng().uniform(0.0, H);
      centres.push_back({cx, cy});
    }
    forEachPixel(*img, [&](std::size_t i, std::uint16_t v) -> std::uint16_t {
      const double x = static_cast<double>(i % static_cast<std::size_t>(W)) + 0.5, y = static_cast<double>(i / static_cast<std::size_t>(W)) + 0.5;
      for (const auto& c : centres)
        if ((x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) <= r * r) return 0;
      return v;
    });
    return true;
  }
};

// Depth smeared along a direction: the mean of the valid depths on a segment
// of length_px centred on each pixel; where the segment crosses an edge (two
// neighbouring samples more than 10 % apart in depth), the stereo match fails
// and the pixel reads invalid.
struct MotionBlur : Fault {
  using Fault::Fault;
  bool message(const std::string&, google::protobuf::Message& m, Time, Time&, bool&) override {
    foxglove::RawImage* img = targetImage(spec().target, m);
    if (!img) return false;
    const int W = static_cast<int>(img->width()), H = static_cast<int>(img->height());
    if (W <= 0 || H <= 0 || img->data().size() < static_cast<std::size_t>(2 * W * H)) return false;
    std::vector<std::uint16_t> src(static_cast<std::size_t>(W * H));
    std::memcpy(src.data(), img->data().data(), 2 * src.size());
    const double a = spec().param("angle_deg") * M_PI / 180.0, half = 0.5 * (spec().param("length_px") - 1.0);
    const int n = static_cast<int>(std::lround(2 * half)) + 1;
    forEachPixel(*img, [&](std::size_t i, std::uint16_t) -> std::uint16_t {
      const double x = static_cast<double>(i % static_cast<std::size_t>(W)), y = static_cast<double>(i / static_cast<std::size_t>(W));
      double sum = 0;
      int count = 0;
      std::uint16_t prev = 0;
      bool edge = false;
      for (int k = 0; k < n; ++k) {
        const double s = n == 1 ? 0.0 : -half + 2 * half * k / (n - 1);
        const long u = std::lround(x + s * std::cos(a)), v = std::lround(y + s * std::sin(a));
        if (u < 0 || v < 0 || u >= W || v >= H) continue;
        const std::uint16_t d = src[static_cast<std::size_t>(v * W + u)];
        if (d == 0) continue;
        edge = edge || (prev != 0 && std::abs(d - prev) > 0.1 * std::min(d, prev));
        sum += d, ++count, prev = d;
      }
      if (count == 0 || edge) return 0;
      return static_cast<std::uint16_t>(std::lround(sum / count));
    });
    return true;
  }
};

// The newest frame of each camera before the onset, sent again with its stamp.
struct StaleImage : WithState<StaleImage> {
  using WithState::WithState;
  void observe(const std::string& topic, const google::protobuf::Message& m) override {
    const auto* img = dynamic_cast<const foxglove::RawImage*>(&m);
    if (!img) return;
    for (auto& [t, bytes] : held_)
      if (t == topic) return void(bytes = img->SerializeAsString());
    held_.emplace_back(topic, img->SerializeAsString());
  }
  bool message(const std::string& topic, google::protobuf::Message& m, Time, Time&, bool&) override {
    foxglove::RawImage* img = targetImage(spec().target, m);
    if (!img) return false;
    for (const auto& [t, bytes] : held_)
      if (t == topic) return img->ParseFromString(bytes);
    return false;  // no frame before the onset: nothing to repeat
  }
  template <class A, class S>
  static void own(A& a, S& s) {
    a(s.held_);
  }
  std::vector<std::pair<std::string, std::string>> held_;  // per topic, in first-seen order
};

struct SensorDelay : Fault {
  using Fault::Fault;
  bool message(const std::string& topic, google::protobuf::Message& m, Time, Time& visible, bool&) override {
    const std::string& t = spec().target;
    const bool hit = (t == "imu" && topic == kImu) || (t == "encoders" && topic == kJoints) ||
                     (t == "contacts" && topic == kContacts) || targetImage(t, m) != nullptr;
    if (!hit) return false;
    visible += fromSeconds(spec().param("delay_ms") * 1e-3);
    return true;
  }
};

// Bias, drift or noise on one IMU channel (base frame).
struct ImuError : Fault {
  enum Model { kBias, kDrift, kNoise };
  ImuError(const FaultSpec& s, std::size_t i, std::uint64_t seed, Model model) : Fault(s, i, seed), model_(model) {}
  bool message(const std::string& topic, google::protobuf::Message& m, Time now, Time&, bool&) override {
    auto* imu = dynamic_cast<ImuReading*>(&m);
    if (topic != kImu || !imu) return false;
    auto* v = spec().target == "gyro" ? imu->mutable_angular_velocity() : imu->mutable_linear_acceleration();
    for (int k = 0; k < v->size() && k < 3; ++k) {
      double e = 0;
      if (model_ == kBias) e = spec().param("bias", static_cast<std::size_t>(k));
      if (model_ == kDrift) e = spec().param("rate", static_cast<std::size_t>(k)) * toSeconds(now - spec().start);
      if (model_ == kNoise) e = rng().normal(0.0, spec().param("stddev"));
      v->Set(k, static_cast<float>(v->Get(k) + e));
    }
    return true;
  }
  Model model_;
};

// The IMU's attitude output rotated about the world's vertical by an angle
// growing from the onset: the heading drifts, and with it the estimate.
struct EstimatorDrift : Fault {
  using Fault::Fault;
  bool message(const std::string& topic, google::protobuf::Message& m, Time now, Time&, bool&) override {
    auto* imu = dynamic_cast<ImuReading*>(&m);
    if (topic != kImu || !imu || imu->orientation_size() != 4) return false;
    const double yaw = spec().param("yaw_rate_deg_s") * M_PI / 180.0 * toSeconds(now - spec().start);
    const Eigen::Quaterniond q(imu->orientation(0), imu->orientation(1), imu->orientation(2), imu->orientation(3));
    const Eigen::Quaterniond d = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * q;
    const double v[4] = {d.w(), d.x(), d.y(), d.z()};
    for (int k = 0; k < 4; ++k) imu->set_orientation(k, static_cast<float>(v[k]));
    return true;
  }
};

// The localization's transform moved, as by a loop closure.
struct MapFrameJump : Fault {
  using Fault::Fault;
  bool message(const std::string&, google::protobuf::Message& m, Time, Time&, bool&) override {
    auto* f = dynamic_cast<LocalizationFrame*>(&m);
    if (!f || f->translation_size() != 3) return false;
    for (int k = 0; k < 3; ++k) f->set_translation(k, f->translation(k) + spec().param("offset", k));
    f->set_yaw(f->yaw() + spec().param("yaw_deg") * M_PI / 180.0);
    return true;
  }
};

struct EncoderNoise : Fault {
  using Fault::Fault;
  bool message(const std::string& topic, google::protobuf::Message& m, Time, Time&, bool&) override {
    auto* js = dynamic_cast<JointState*>(&m);
    if (topic != kJoints || !js) return false;
    for (int j : jointsOf(spec().target))
      if (j < js->position_size()) {
        const double n = rng().normal(0.0, spec().param("stddev"));
        js->set_position(j, static_cast<float>(js->position(j) + n));
      }
    return true;
  }
};

struct EncoderStuck : WithState<EncoderStuck> {
  using WithState::WithState;
  bool message(const std::string& topic, google::protobuf::Message& m, Time, Time&, bool&) override {
    auto* js = dynamic_cast<JointState*>(&m);
    if (topic != kJoints || !js) return false;
    const std::vector<int> joints = jointsOf(spec().target);
    if (!held_) {
      position_.clear();
      for (int j : joints) position_.push_back(j < js->position_size() ? js->position(j) : 0.0f);
      held_ = true;
    }
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (joints[i] < js->position_size() && joints[i] < js->velocity_size()) {
        js->set_position(joints[i], position_[i]);
        js->set_velocity(joints[i], 0.0f);
      }
    return true;
  }
  template <class A, class S>
  static void own(A& a, S& s) {
    a(s.held_, s.position_);
  }
  bool held_ = false;
  std::vector<float> position_;
};

struct ContactReading : Fault {
  ContactReading(const FaultSpec& s, std::size_t i, std::uint64_t seed, bool reads) : Fault(s, i, seed), reads_(reads) {}
  bool message(const std::string& topic, google::protobuf::Message& m, Time, Time&, bool&) override {
    auto* fc = dynamic_cast<FootContact*>(&m);
    if (topic != kContacts || !fc) return false;
    for (int l : legsOf(spec().target)) {
      if (l < fc->contact_size()) fc->set_contact(l, reads_);
      if (!reads_ && l < fc->normal_force_size()) fc->set_normal_force(l, 0.0f);
    }
    return true;
  }
  bool reads_;
};

// Timing of the target task(s): latency set, period and latency stretched, or the release skipped.
struct TaskTimingFault : Fault {
  enum Model { kLatency, kSkip, kFail, kLoad, kJitter };
  TaskTimingFault(const FaultSpec& s, std::size_t i, std::uint64_t seed, Model model) : Fault(s, i, seed), model_(model) {}
  bool release(const std::string& task, TaskRelease& r) override {
    if (spec().target != "all" && spec().target != task) return false;
    if (model_ == kLatency) r.latency = fromSeconds(spec().param("latency_ms") * 1e-3);
    if (model_ == kSkip) r.skip = true;
    if (model_ == kFail) r.fail = true;
    if (model_ == kLoad) {
      const double k = spec().param("factor");
      r.period = static_cast<Time>(std::llround(static_cast<double>(r.period) * k));
      r.latency = static_cast<Time>(std::llround(static_cast<double>(r.latency) * k));
    }
    if (model_ == kJitter) r.latency += fromSeconds(rng().uniform(0.0, spec().param("max_ms") * 1e-3));
    return true;
  }
  Model model_;
};

struct FrictionChange : Fault {
  using Fault::Fault;
  void world(FaultEffects& fx) override { fx.friction = spec().param("mu"); }
};

struct Payload : Fault {
  using Fault::Fault;
  void world(FaultEffects& fx) override {
    fx.payload_kg += spec().param("mass");
    for (int k = 0; k < 3; ++k) fx.payload_offset[k] = spec().param("offset", k);
  }
};

struct DriveFault : Fault {
  enum Model { kLimit, kScale, kDead };
  DriveFault(const FaultSpec& s, std::size_t i, std::uint64_t seed, Model model) : Fault(s, i, seed), model_(model) {}
  bool drive(DriveFaults& d) override {
    for (int j : jointsOf(spec().target)) {
      if (model_ == kLimit) d.torque_limit[j] = std::min(d.torque_limit[j], spec().param("limit"));
      if (model_ == kScale) d.torque_scale[j] *= spec().param("gain");
      if (model_ == kDead) d.torque_scale[j] = 0.0;
    }
    return true;
  }
  Model model_;
};

using Maker = std::function<std::unique_ptr<Fault>(const FaultSpec&, std::size_t, std::uint64_t)>;

template <class T, class... Args>
Maker make(Args... args) {
  return [=](const FaultSpec& s, std::size_t i, std::uint64_t seed) { return std::make_unique<T>(s, i, seed, args...); };
}

// Every type of fault_types.hpp's table, by name (a test checks both lists agree).
const std::map<std::string, Maker>& makers() {
  static const std::map<std::string, Maker> m = {
      {"push", make<Push>()},
      {"camera_dropout", make<CameraDropout>()},
      {"depth_noise", make<DepthNoise>()},
      {"sunlight_holes", make<SunlightHoles>()},
      {"motion_blur", make<MotionBlur>()},
      {"stale_image", make<StaleImage>()},
      {"sensor_delay", make<SensorDelay>()},
      {"imu_bias", make<ImuError>(ImuError::kBias)},
      {"imu_drift", make<ImuError>(ImuError::kDrift)},
      {"imu_noise", make<ImuError>(ImuError::kNoise)},
      {"estimator_drift", make<EstimatorDrift>()},
      {"map_frame_jump", make<MapFrameJump>()},
      {"encoder_noise", make<EncoderNoise>()},
      {"encoder_stuck", make<EncoderStuck>()},
      {"contact_false", make<ContactReading>(true)},
      {"contact_missing", make<ContactReading>(false)},
      {"mpc_overrun", make<TaskTimingFault>(TaskTimingFault::kLatency)},
      {"mpc_skip", make<TaskTimingFault>(TaskTimingFault::kSkip)},
      {"mpc_nonconvergence", make<TaskTimingFault>(TaskTimingFault::kFail)},
      {"perception_overrun", make<TaskTimingFault>(TaskTimingFault::kLatency)},
      {"cpu_load", make<TaskTimingFault>(TaskTimingFault::kLoad)},
      {"release_jitter", make<TaskTimingFault>(TaskTimingFault::kJitter)},
      {"torque_limit", make<DriveFault>(DriveFault::kLimit)},
      {"weak_joint", make<DriveFault>(DriveFault::kScale)},
      {"dead_joint", make<DriveFault>(DriveFault::kDead)},
      {"friction_change", make<FrictionChange>()},
      {"payload", make<Payload>()},
  };
  return m;
}

}  // namespace

bool faultTypeImplemented(const std::string& type) { return makers().count(type) > 0; }

FaultInjector::FaultInjector(const std::vector<FaultSpec>& plan, std::uint64_t seed) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto it = makers().find(plan[i].type);
    if (it == makers().end()) throw std::invalid_argument("fault type " + plan[i].type + " has no implementation");
    faults_.push_back(it->second(plan[i], i, seed));
  }
}

FaultInjector::~FaultInjector() = default;

FaultEffects FaultInjector::update(Time t, std::vector<FaultEvent>& events) {
  FaultEffects fx;
  for (auto& f : faults_) {
    f->track(t, events);
    if (f->activeAt(t)) {
      const FaultEffects before = fx;
      f->world(fx);
      if (!(fx == before)) f->altered(t);
    }
  }
  return fx;
}

bool FaultInjector::message(const std::string& topic, google::protobuf::Message& msg, Time now, Time& visible) {
  bool keep = true;
  for (auto& f : faults_) {
    if (f->activeAt(now) && keep && f->message(topic, msg, now, visible, keep)) f->altered(now);
    if (!f->activeAt(now)) f->observe(topic, msg);
  }
  return keep;
}

void FaultInjector::release(const std::string& task, Time t, TaskRelease& r) {
  for (auto& f : faults_)
    if (f->activeAt(t) && f->release(task, r)) f->altered(t);
}

DriveFaults FaultInjector::drive(Time t) {
  DriveFaults d;
  for (auto& f : faults_)
    if (f->activeAt(t) && f->drive(d)) f->altered(t);
  return d;
}

std::vector<FaultActivity> FaultInjector::activity() const {
  std::vector<FaultActivity> out;
  for (const auto& f : faults_) out.push_back(f->activity());
  return out;
}

template <class A, class S>
void FaultInjector::fields(A& a, S& s) {
  a.tag("faults");
  std::uint64_t n = s.faults_.size();
  a(n);
  if (n != s.faults_.size()) throw ArchiveError("snapshot: fault plan differs from the scenario's");
  for (auto& f : s.faults_) a(*f);
}
template void FaultInjector::fields(ArchiveWriter&, const FaultInjector&);
template void FaultInjector::fields(ArchiveReader&, FaultInjector&);

}  // namespace terrace
