// terrace run: one closed-loop run of a scenario, recorded and summarised.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "engine/core/profiler.hpp"
#include "engine/harness/simulation.hpp"
#include "logs/recorder.hpp"
#include "replay/snapshot.hpp"

namespace terrace {
namespace {

void writeSummary(const std::string& path, const Scenario& s, const Simulation& sim, Time simulated, double wall_s,
                  const std::string& hash, std::uint64_t messages, const Profiler& prof) {
  const BaseState b = sim.world().base();
  const RunMonitor& m = sim.monitor();
  JsonWriter j;
  j.begin();
  j.field("scenario", s.name);
  j.field("scenario_path", s.path);
  j.field("seed", s.seed);
  j.field("sim_time_s", toSeconds(simulated));
  j.field("wall_time_s", wall_s);
  j.field("realtime_factor", wall_s > 0 ? toSeconds(simulated) / wall_s : 0.0);
  j.field("fell", m.fell);
  if (m.fell) {
    j.field("fell_at_s", toSeconds(m.fell_at));
    j.field("fell_reason", m.fell_reason);
  }
  j.key("final_base_position");
  j.array({b.position.x(), b.position.y(), b.position.z()});
  j.field("base_height_rms_error", m.height_samples ? std::sqrt(m.height_sq_error_sum / m.height_samples) : 0.0);
  j.field("base_height_max_error", m.max_height_error);
  j.field("mean_forward_velocity", m.velocity_samples ? m.forward_velocity_sum / m.velocity_samples : 0.0);
  j.field("velocity_rms_error", m.velocity_samples ? std::sqrt(m.velocity_sq_error_sum / m.velocity_samples) : 0.0);
  std::uint64_t nonconverged = 0;
  if (const TopicId id = sim.bus().find("/mpc/status"))
    if (const MpcStatus* st = sim.bus().latest<MpcStatus>(id)) nonconverged = st->nonconverged_count();
  j.field("mpc_nonconverged_count", nonconverged);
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
  j.field("log_hash", hash);
  j.field("message_count", messages);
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
  const std::string tmp = path + ".tmp";
  std::ofstream f(tmp, std::ios::trunc);
  f << j.str() << "\n";
  f.close();
  if (!f || std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot write summary");
}

}  // namespace

RunOutcome runCommand(const RunOptions& o) {
  RunOutcome out;
  Scenario scenario;
  RobotModel model;
  std::optional<SnapshotFile> snapshot;
  try {
    if (!o.resume.empty()) {
      snapshot.emplace(o.resume);
      const SnapshotHeader& h = snapshot->header();
      scenario = parseScenario(h.scenario_path, h.scenario_text);
      scenario.seed = h.seed;
      scenario.duration = h.duration;
      model = parseRobotModel(h.robot_text, h.robot_path);
    } else {
      scenario = loadScenario(o.scenario);
      model = loadRobotModel(scenario.robot);
    }
  } catch (const std::exception& e) {
    std::cerr << "terrace run: " << e.what() << "\n";
    out.exit_code = kExitBadInput;
    return out;
  }
  if (o.seed) scenario.seed = *o.seed;
  if (o.duration_s) {
    if (!(*o.duration_s > 0) || *o.duration_s > 3600) {
      std::cerr << "terrace run: --duration must be in (0, 3600] s\n";
      out.exit_code = kExitBadInput;
      return out;
    }
    scenario.duration = fromSeconds(*o.duration_s);
  }
  const Time end = scenario.duration;
  std::optional<Time> snap_at;
  if (o.snapshot_at_s) {
    snap_at = fromSeconds(*o.snapshot_at_s);
    if (o.snapshot.empty() || *snap_at < 0 || *snap_at > end) {
      std::cerr << "terrace run: --snapshot-at needs --snapshot FILE and a time within the run\n";
      out.exit_code = kExitBadInput;
      return out;
    }
  }

  Profiler prof;
  Simulation sim(scenario, model, &prof);
  const std::string robot_text = snapshot ? snapshot->header().robot_text : readRobotDescription(scenario.robot);
  RunInfo info{scenario.name, scenario.path,  scenario.text,       scenario.robot, robot_text, scenario.seed,
               end,           snapshot ? snapshot->header().time : 0, snapshot ? "resume" : "run"};
  // The fingerprint of this run: the Mesa it rendered with, if any, as loaded.
  Fingerprint fp = buildFingerprint();
  if (const std::string mesa = loadedMesaVersion(); !mesa.empty()) fp.setPlatform("mesa", mesa);
  out.platform = fp.platform;
  RecorderOptions ro;
  ro.compression = o.compression == "none" ? mcap::Compression::None : mcap::Compression::Zstd;
  ro.zstd_level = o.zstd_level;
  std::unique_ptr<Recorder> rec;
  try {
    rec = std::make_unique<Recorder>(o.record, ro, info, fp);
  } catch (const std::exception& e) {
    std::cerr << "terrace run: " << e.what() << "\n";
    out.exit_code = kExitBadInput;
    return out;
  }
  sim.bus().setSink(rec.get());
  sim.engine().setObserver(rec.get());
  if (snapshot) {
    try {
      snapshot->restore(sim, *rec);
    } catch (const std::exception& e) {
      std::cerr << "terrace run: " << e.what() << "\n";
      out.exit_code = kExitBadInput;
      return out;
    }
  }

  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  const double t0 = Profiler::nowMs();
  const auto runTo = [&](Time target) {
    // Slices of one logical second, only for the progress line.
    while (sim.engine().now() < target) {
      const Time next = std::min(target, (sim.engine().now() / kSecond + 1) * kSecond);
      sim.runUntil(next);
      if (progress) std::fprintf(stderr, "\r[terrace run] %s  %.1f / %.1f s", scenario.name.c_str(), toSeconds(next), toSeconds(end));
    }
  };
  if (snap_at) {
    runTo(*snap_at);
    SnapshotHeader h{scenario.path, scenario.text, scenario.robot, robot_text, scenario.seed, end, *snap_at,
                     fp.platform};
    writeSnapshot(o.snapshot, h, sim, *rec);
  }
  runTo(end);
  // The closed-loop verdict goes into the log, so verify can check it on a log alone.
  const RunMonitor& mon = sim.monitor();
  KeyValues verdict = {{"fell", mon.fell ? "true" : "false"}};
  if (mon.fell) {
    verdict.emplace_back("fell_at_ns", std::to_string(mon.fell_at));
    verdict.emplace_back("fell_reason", mon.fell_reason);
  }
  rec->finish(end, verdict);
  const double wall_s = (Profiler::nowMs() - t0) * 1e-3;
  const Time simulated = end - (snapshot ? snapshot->header().time : 0);
  if (progress) std::fprintf(stderr, "\n");

  out.hash = rec->chain().hex();
  out.messages = rec->messageCount();
  out.seed = scenario.seed;
  out.scenario_name = scenario.name;
  const BaseState b = sim.world().base();
  if (!o.quiet) {
    std::printf("%s seed=%llu sim=%.2fs wall=%.2fs rtf=%.1fx fell=%s base=[%.3f, %.3f, %.3f] hash=%s%s%s\n", scenario.name.c_str(),
                static_cast<unsigned long long>(scenario.seed), toSeconds(simulated), wall_s,
                wall_s > 0 ? toSeconds(simulated) / wall_s : 0.0,
                sim.monitor().fell ? "yes" : "no", b.position.x(), b.position.y(), b.position.z(), out.hash.c_str(),
                o.record.empty() ? "" : " log=", o.record.c_str());
  }
  if (!o.summary_json.empty()) {
    try {
      writeSummary(o.summary_json, scenario, sim, simulated, wall_s, out.hash, out.messages, prof);
    } catch (const std::exception& e) {
      std::cerr << "terrace run: " << e.what() << "\n";
      out.exit_code = kExitBadInput;
    }
  }
  return out;
}

}  // namespace terrace
