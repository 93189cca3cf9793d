#include "run/run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <memory>

#include "engine/core/number_text.hpp"
#include "engine/core/exit_code.hpp"
#include "engine/core/profiler.hpp"
#include "engine/harness/simulation.hpp"
#include "replay/snapshot.hpp"
#include "run/json.hpp"

#include <yaml-cpp/yaml.h>


namespace terrace {
namespace {


void writeCriteria(JsonWriter& j, const std::vector<CriterionResult>& criteria) {
  j.beginArray();
  for (const CriterionResult& c : criteria) {
    j.begin();
    j.field("name", c.name);
    j.field("type", c.type);
    j.field("passed", c.passed);
    if (!c.judged) j.field("judged", false);
    j.key("value");
    if (c.value)
      j.value(*c.value);
    else
      j.raw("null");
    j.field("limit", c.limit);
    j.field("detail", c.detail);
    j.end();
  }
  j.endArray();
}

}  // namespace

std::string buildJson(const BuildIdentity& b) {
  JsonWriter j;
  j.begin();
  j.field("version", b.version);
  j.field("commit", b.commit);
  j.field("dirty", b.dirty);
  j.field("fingerprint", b.fingerprint);
  if (!b.binary.empty()) j.field("binary", b.binary);
  j.end();
  return j.str();
}

namespace {

std::string summaryJson(const RunResult& r, const Simulation& sim, const Profiler& prof) {
  const Scenario& s = r.scenario;
  const RunMonitor& m = sim.monitor();
  JsonWriter j;
  j.begin();
  j.field("scenario", s.name);
  j.field("scenario_path", s.path);
  j.field("seed", s.seed);
  j.key("variations");
  j.raw(variationsJson(s.variations));
  j.field("passed", r.passed);
  j.key("criteria");
  writeCriteria(j, r.criteria);
  j.field("sim_time_s", toSeconds(r.simulated));
  j.field("wall_time_s", r.wall_s);
  j.field("realtime_factor", r.wall_s > 0 ? toSeconds(r.simulated) / r.wall_s : 0.0);
  j.field("fell", m.fell);
  if (m.fell) {
    j.field("fell_at_s", toSeconds(m.fell_at));
    j.field("fell_reason", m.fell_reason);
  }
  j.key("final_base_position");
  j.array({r.final_base_position[0], r.final_base_position[1], r.final_base_position[2]});
  j.field("base_height_rms_error", m.height_samples ? std::sqrt(m.height_sq_error_sum / m.height_samples) : 0.0);
  j.field("base_height_max_error", m.max_height_error);
  j.field("mean_forward_velocity", m.velocity_samples ? m.forward_velocity_sum / m.velocity_samples : 0.0);
  j.field("velocity_rms_error", m.velocity_samples ? std::sqrt(m.velocity_sq_error_sum / m.velocity_samples) : 0.0);
  std::uint64_t nonconverged = 0;
  if (const TopicId id = sim.bus().find("/mpc/status"))
    if (const MpcStatus* st = sim.bus().latest<MpcStatus>(id)) nonconverged = st->nonconverged_count();
  j.field("mpc_nonconverged_count", nonconverged);
  // Releases skipped because the task's previous work was still in flight, per task with a modelled latency.
  j.key("overruns");
  j.begin();
  const Engine& engine = sim.engine();
  for (std::size_t i = 0; i < engine.tasks().size(); ++i)
    if (engine.tasks()[i].latency.max() > 0) j.field(engine.tasks()[i].name, engine.overruns(i));
  j.end();
  // The newest perception update, for scripts (campaigns, certification).
  if (const TopicId id = sim.bus().find("/perception/snapshot"))
    if (const PerceptionOutput* p = sim.bus().latest<PerceptionOutput>(id)) {
      j.key("perception");
      j.begin();
      j.field("stamp_s", toSeconds(p->stamp_ns()));
      j.key("flags");
      j.beginArray();
      for (const std::string& f : p->flags()) j.value(f);
      j.endArray();
      j.field("observed_cells", static_cast<std::uint64_t>(p->observed_cells()));
      j.field("steppable_cells", static_cast<std::uint64_t>(p->steppable_cells()));
      j.field("planes", static_cast<std::uint64_t>(p->planes_size()));
      j.field("any_free", p->any_free());
      j.field("torso_reference_height", p->torso_reference_height());
      j.end();
    }
  j.field("log_hash", r.hash);
  j.field("message_count", r.messages);
  j.key("build");
  j.raw(buildJson(r.build));
  j.key("timing");
  j.begin();
  // Task names, plus the names the locomotion benchmarks use for the same tasks.
  const auto alias = [](const std::string& task) -> std::string {
    if (task == "mpc") return "mpc_iteration";
    if (task == "controller") return "wbc";
    return "";
  };
  std::vector<std::pair<std::string, TimingStats>> entries;
  for (const TimingStats& t : prof.stats()) {
    entries.emplace_back(t.name, t);
    if (s.controller.type == "mpc" && !alias(t.name).empty()) entries.emplace_back(alias(t.name), t);
  }
  for (const auto& [name, t] : entries) {
    j.key(name);
    j.begin();
    j.field("count", static_cast<std::uint64_t>(t.count));
    j.field("median_ms", t.median_ms);
    j.field("p99_ms", t.p99_ms);
    j.field("total_ms", t.total_ms);
    j.end();
  }
  j.end();
  j.end();
  return j.str();
}

// A YAML value in flow style, one line (for command lines).
std::string flowYaml(const std::string& text) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << YAML::Load(text);
  return e.c_str();
}

}  // namespace

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string runCommandLine(const std::string& scenario_path, std::uint64_t seed, std::optional<double> duration_s,
                           const std::vector<ScenarioOverride>& overrides) {
  std::string cmd = "terrace run " + shellQuote(scenario_path) + " --seed " + std::to_string(seed);
  if (duration_s) cmd += " --duration " + shortestText(*duration_s);
  for (const ScenarioOverride& o : overrides) {
    if (o.append) {
      const YAML::Node list = YAML::Load(o.value);
      for (std::size_t i = 0; i < list.size(); ++i) cmd += " --fault " + shellQuote(flowYaml(YAML::Dump(list[i])));
    } else {
      cmd += " --set " + shellQuote(o.key + "=" + flowYaml(o.value));
    }
  }
  return cmd;
}

std::string variationsJson(const std::vector<DrawnVariation>& vs) {
  JsonWriter j;
  j.begin();
  for (const DrawnVariation& v : vs) {
    j.key(v.key);
    if (v.numeric)
      j.value(std::strtod(v.value.c_str(), nullptr));
    else
      j.value(v.value);
  }
  j.end();
  return j.str();
}

std::string criteriaJson(const std::vector<CriterionResult>& criteria) {
  JsonWriter j;
  writeCriteria(j, criteria);
  return j.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  // Written, flushed to the disk, then renamed: after a crash or a power loss
  // readers find the old file or the new one, never a part of it.
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  bool ok = fd >= 0;
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  if (fd >= 0) ok = ::close(fd) == 0 && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write");
  }
  // The rename itself reaches the disk with the folder's entry.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

RunResult runScenario(const RunRequest& rq) {
  RunResult out;
  Scenario& scenario = out.scenario;
  RobotModel model;
  std::optional<SnapshotFile> snapshot;
  try {
    if (!rq.resume.empty()) {
      snapshot.emplace(rq.resume);
      const SnapshotHeader& h = snapshot->header();
      LoadOptions lo;
      lo.seed = h.seed;
      if (!h.timing_text.empty()) lo.timing_file_text = h.timing_text;
      scenario = parseScenario(h.scenario_path, h.scenario_text, lo);
      scenario.duration = h.duration;
      model = parseRobotModel(h.robot_text, h.robot_path);
    } else {
      scenario = loadScenario(rq.scenario_path, rq.load);
      model = loadRobotModel(scenario.robot);
    }
  } catch (const std::exception& e) {
    throw RunError(kExitBadInput, e.what());
  }
  if (rq.duration_s) {
    if (!(*rq.duration_s > 0) || *rq.duration_s > 3600) throw RunError(kExitBadInput, "--duration must be in (0, 3600] s");
    scenario.duration = fromSeconds(*rq.duration_s);
  }
  const Time end = scenario.duration;
  std::optional<Time> snap_at;
  if (rq.snapshot_at_s) {
    snap_at = fromSeconds(*rq.snapshot_at_s);
    if (rq.snapshot.empty() || *snap_at < 0 || *snap_at > end)
      throw RunError(kExitBadInput, "--snapshot-at needs --snapshot FILE and a time within the run");
  }

  Profiler prof;
  Simulation sim(scenario, model, &prof);
  sim.setConcurrency(rq.concurrency);
  const std::string robot_text = snapshot ? snapshot->header().robot_text : readRobotDescription(scenario.robot);
  RunInfo info{scenario.name, scenario.path,  scenario.text,       scenario.robot, robot_text, scenario.seed,
               end,           snapshot ? snapshot->header().time : 0, snapshot ? "resume" : "run",
               variationsJson(scenario.variations),
               snapshot ? "terrace run --resume " + shellQuote(rq.resume)
                        : runCommandLine(rq.scenario_path, scenario.seed, rq.duration_s, rq.load.overrides),
               scenario.timing.file_text};
  // The fingerprint of this run: the Mesa it rendered with, if any, as loaded.
  Fingerprint fp = buildFingerprint();
  if (const std::string mesa = loadedMesaVersion(); !mesa.empty()) fp.setPlatform("mesa", mesa);
  out.platform = fp.platform;
  out.build = thisBuild(fp);
  std::unique_ptr<Recorder> rec;
  try {
    rec = std::make_unique<Recorder>(rq.record, rq.recorder, info, fp);
  } catch (const std::exception& e) {
    throw RunError(kExitBadInput, e.what());
  }
  sim.bus().setSink(rec.get());
  sim.engine().setObserver(rec.get());
  if (snapshot) {
    try {
      snapshot->restore(sim, *rec);
    } catch (const std::exception& e) {
      throw RunError(kExitBadInput, e.what());
    }
  }

  const double t0 = Profiler::nowMs();
  const auto runTo = [&](Time target) {
    // Slices of one logical second, only for the progress callback.
    while (sim.engine().now() < target) {
      const Time next = std::min(target, (sim.engine().now() / kSecond + 1) * kSecond);
      sim.runUntil(next);
      if (rq.progress) rq.progress(scenario, next, end);
    }
  };
  if (snap_at) {
    runTo(*snap_at);
    SnapshotHeader h{scenario.path, scenario.text, scenario.robot, robot_text, scenario.timing.file_text, scenario.seed, end, *snap_at, fp.platform};
    writeSnapshot(rq.snapshot, h, sim, *rec);
  }
  runTo(end);
  // The closed-loop verdict goes into the log, so verify can check it on a log alone.
  const RunMonitor& mon = sim.monitor();
  out.criteria = sim.criteria();
  out.passed = allPassed(out.criteria);
  KeyValues verdict = {{"fell", mon.fell ? "true" : "false"}};
  if (mon.fell) {
    verdict.emplace_back("fell_at_ns", std::to_string(mon.fell_at));
    verdict.emplace_back("fell_reason", mon.fell_reason);
  }
  verdict.emplace_back("passed", out.passed ? "true" : "false");
  verdict.emplace_back("criteria", criteriaJson(out.criteria));
  KeyValues profile;
  for (const TimingStats& t : prof.stats()) {
    profile.emplace_back(t.name + ".count", std::to_string(t.count));
    profile.emplace_back(t.name + ".median_ms", jsonNumber(t.median_ms));
    profile.emplace_back(t.name + ".p99_ms", jsonNumber(t.p99_ms));
    profile.emplace_back(t.name + ".quantiles_ms", numberList(t.quantiles_ms));
  }
  profile.emplace_back("quantile_p", numberList(std::vector<double>(kProfileQuantiles.begin(), kProfileQuantiles.end())));
  rec->writeMetadata("terrace.profile", profile);
  rec->finish(end, verdict);
  out.wall_s = (Profiler::nowMs() - t0) * 1e-3;
  out.simulated = end - (snapshot ? snapshot->header().time : 0);
  out.hash = rec->chain().hex();
  out.messages = rec->messageCount();
  out.fell = mon.fell;
  const BaseState b = sim.world().base();
  out.final_base_position = {b.position.x(), b.position.y(), b.position.z()};
  out.summary_json = summaryJson(out, sim, prof);
  return out;
}

}  // namespace terrace
