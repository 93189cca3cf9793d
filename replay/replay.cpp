#include "replay/replay.hpp"

#include <deque>
#include <set>

#include "engine/harness/stack.hpp"
#include "engine/msgs/terrace_msgs.pb.h"
#include "engine/robot/robot_model.hpp"
#include "logs/log_scenario.hpp"

namespace terrace {
namespace {

// Forwards to the recorder and keeps the stack's outputs for comparison.
class ReplaySink : public RecordSink {
 public:
  ReplaySink(Recorder& rec, std::set<TopicId> outputs) : rec_(rec), outputs_(std::move(outputs)) {}
  void declare(TopicId id, const Topic& t) override { rec_.declare(id, t); }
  void record(TopicId id, Time log_time, Time publish_time, const std::string& bytes) override {
    rec_.record(id, log_time, publish_time, bytes);
    if (outputs_.count(id)) produced.push_back({id, 0, log_time, publish_time, bytes});
  }
  std::deque<LogMessage> produced;

 private:
  Recorder& rec_;
  std::set<TopicId> outputs_;
};

std::uint64_t parseCount(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 18)
    throw ReplayError("bad number '" + s + "' in the log's terrace.run record");
  return std::stoull(s);
}

}  // namespace

ReplayResult replayLog(const LogFile& log, const std::string& record_path, const Tolerances* tolerances) {
  const std::string* scenario_text = log.attachment("scenario.yaml");
  const std::string* robot_text = log.attachment("robot.urdf");
  if (!scenario_text || !robot_text) throw ReplayError(log.path() + ": the log carries no scenario.yaml/robot.urdf attachment");
  const std::string scenario_path = log.metadataValue("terrace.run", "scenario_path");
  Scenario scenario;
  RobotModel model;
  LoadOptions load = loadOptionsOf(log);  // the run's seed (the variations are drawn from it) and timing file
  const std::string seed = log.metadataValue("terrace.run", "seed");
  if (!seed.empty()) load.seed = parseCount(seed);  // a bad one is an error here
  try {
    scenario = parseScenario(scenario_path, *scenario_text, load);
    model = parseRobotModel(*robot_text, log.metadataValue("terrace.run", "robot_path"));
  } catch (const std::exception& e) {
    throw ReplayError(log.path() + ": stored scenario or robot rejected: " + e.what());
  }

  if (log.startTime() != 0)
    throw ReplayError(log.path() + ": the log starts at " + std::to_string(log.startTime()) +
                      " ns (resumed from a snapshot); the stack's inputs before that are not in it, so replay needs a log "
                      "recorded from the start");

  if (!log.digestOnlyTopics().empty())
    throw ReplayError(log.path() + ": a thinned log (" + std::to_string(log.digestOnlyTopics().size()) +
                      " channels kept as window digests, not bytes, e.g. " + log.digestOnlyTopics().front() +
                      "): the stack's inputs are not all in it, so it cannot be replayed; verify a run against it instead");

  // Same topics, same ids as the original run. A channel that never carried a
  // message is absent from the data section; its id is held by a placeholder.
  Bus bus;
  for (const LogChannel& c : log.channels()) {
    if (c.id == kHashChannelId) continue;
    while (bus.topics().size() + 1 < c.id)
      bus.declareTopic("/terrace/unused/" + std::to_string(bus.topics().size() + 1), nullptr, true);
    const google::protobuf::Descriptor* type =
        google::protobuf::DescriptorPool::generated_pool()->FindMessageTypeByName(c.schema_name);
    bus.declareTopic(c.topic, type, true);
  }
  StackTopics topics;
  try {
    topics = declareStackInternalTopics(bus, scenario, findStackTopics(bus, scenario));
  } catch (const std::exception& e) {
    throw ReplayError(log.path() + ": " + e.what());
  }
  const TopicId task_events = bus.find("/engine/task_events");
  if (!task_events) throw ReplayError(log.path() + ": the log has no /engine/task_events channel");
  Stack stack(model, scenario, topics);
  const std::vector<TopicId> outs = stack.outputs();
  const std::set<TopicId> outputs(outs.begin(), outs.end());

  RunInfo info;
  info.scenario_name = scenario.name;
  info.scenario_path = scenario_path;
  info.scenario_text = *scenario_text;
  info.robot_path = log.metadataValue("terrace.run", "robot_path");
  info.robot_text = *robot_text;
  info.timing_text = scenario.timing.file_text;
  info.seed = scenario.seed;
  info.duration = log.endTime();
  info.start = log.startTime();
  info.origin = "replay";
  info.variations = log.metadataValue("terrace.run", "variations");
  if (info.variations.empty()) info.variations = "{}";
  Recorder recorder(record_path, RecorderOptions{}, info, buildFingerprint());
  ReplaySink sink(recorder, outputs);
  bus.setSink(&sink);

  ReplayResult result;
  Time now = std::numeric_limits<Time>::min();
  const auto& messages = log.messages();
  std::vector<bool> injected(messages.size(), false);
  // An input that was in flight (published before the instant it became
  // visible) is put back in flight before the instant's delivery, so it is
  // delivered among the replayed stack's outputs of the same visible time in
  // the run's order (by publish time, the bus's tie-break).
  const auto advance = [&](Time t, std::size_t from) {
    if (t <= now) return;
    for (std::size_t j = from; j < messages.size() && messages[j].log_time == t; ++j) {
      const LogMessage& x = messages[j];
      if (x.channel == kHashChannelId || outputs.count(x.channel) || !(x.publish_time < x.log_time)) continue;
      bus.deliverBytes(x.channel, x.data, x.publish_time, x.log_time);
      injected[j] = true;
    }
    now = t;
    bus.setNow(t);
    recorder.beginInstant(t);
    bus.deliverUpTo(t);
  };
  const auto diverge = [&](Divergence d) {
    result.divergence = std::move(d);
    return result;
  };
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const LogMessage& m = messages[i];
    if (m.channel == kHashChannelId || injected[i]) continue;
    advance(m.log_time, i);
    if (injected[i]) continue;  // put back in flight by this instant's advance
    const TopicId id = m.channel;
    if (outputs.count(id)) {
      if (sink.produced.empty()) {
        Divergence d;
        d.found = true;
        d.log_time = m.log_time;
        d.channel = bus.topic(id).name;
        d.field = "(message)";
        d.a = "recorded";
        d.b = "not produced";
        d.what = "the replayed stack did not publish this output";
        return diverge(d);
      }
      LogMessage mine = sink.produced.front();
      sink.produced.pop_front();
      const std::string& topic = bus.topic(id).name;
      Divergence d = compareMessages(log, m, log, mine, tolerances ? tolerances->forTopic(topic) : 0.0);
      if (d.found) return diverge(d);
      if (tolerances && (mine.data != m.data || mine.publish_time != m.publish_time)) {
        ++result.inexact[topic];
        const auto a = log.decode(m), b = log.decode(mine);
        if (a && b) result.max_error[topic] = std::max(result.max_error[topic], maxFloatDifference(*a, *b));
      } else if (tolerances) {
        result.max_error.emplace(topic, 0.0);
      }
      ++result.outputs_checked;
      continue;
    }
    bus.deliverBytes(id, m.data, m.publish_time, m.log_time);
    if (id == task_events) {
      TaskEvent ev;
      if (!ev.ParseFromString(m.data)) throw ReplayError(log.path() + ": undecodable task event at " + std::to_string(m.log_time));
      TaskContext ctx(bus, ev.start_ns(), ev.start_ns() + ev.latency_ns(), ev.forced_failure());
      if (stack.run(ev.task(), ctx)) ++result.tasks_run;
    }
  }
  const Time end = log.endTime();
  if (end > now) bus.deliverUpTo(end - 1);
  if (!sink.produced.empty()) {
    Divergence d;
    d.found = true;
    d.log_time = sink.produced.front().log_time;
    d.channel = bus.topic(sink.produced.front().channel).name;
    d.field = "(message)";
    d.a = "not recorded";
    d.b = "produced";
    d.what = "the replayed stack published an output the log does not have";
    return diverge(d);
  }
  recorder.finish(end);
  result.hash = recorder.chain().hex();
  return result;
}

}  // namespace terrace
