// Running a campaign: one child process per case, results merged, JUnit, table.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "campaign/campaign.hpp"
#include "engine/core/exit_code.hpp"
#include "check/requirements.hpp"
#include "campaign/report.hpp"
#include "engine/core/profiler.hpp"
#include "logs/log_file.hpp"
#include "logs/manifest.hpp"
#include "process/child_process.hpp"
#include "replay/verify.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace {

namespace fs = std::filesystem;

constexpr int kOk = kExitOk, kFailed = kExitDiffers, kBadInput = kExitBadInput, kBadResults = kExitBadLog;

// This campaign's build (each case's result names the build that ran it; this one stands in for a case that crashed).
const std::string& campaignBuild() {
  static const std::string b = buildJson(thisBuild(buildFingerprint()));
  return b;
}


std::string casePath(const std::string& dir, const std::string& id) { return (fs::path(dir) / "cases" / (id + ".json")).string(); }
std::string logPath(const std::string& dir, const std::string& id) { return (fs::path(dir) / "logs" / (id + ".mcap")).string(); }
std::string stderrPath(const std::string& dir, const std::string& id) { return (fs::path(dir) / "cases" / (id + ".stderr")).string(); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string reproduceCommand(const CampaignCase& c) {
  std::string cmd = runCommandLine(c.scenario_path, c.seed, c.duration_s, c.overrides);
  cmd += " --record " + shellQuote(c.id + ".mcap");
  if (!c.golden.empty()) cmd += " && terrace verify " + shellQuote(c.id + ".mcap") + " --golden " + shellQuote(c.golden);
  return cmd;
}

void caseHeader(JsonWriter& j, const CampaignCase& c) {
  j.field("id", c.id);
  j.field("scenario", c.scenario_name);
  j.field("scenario_path", c.scenario_path);
  j.field("seed", c.seed);
  j.field("variant", c.variant);
  j.field("fault_plan", c.fault_plan);
}

// The faults as run (drawn values written in): what `terrace fmea` counts a case under.
std::string faultsJson(const std::vector<FaultSpec>& faults) {
  JsonWriter j;
  j.beginArray();
  for (const FaultSpec& f : faults) {
    j.begin();
    j.field("type", f.type);
    j.field("target", f.target);
    j.field("start_s", toSeconds(f.start));
    j.field("duration_s", toSeconds(f.duration));
    j.end();
  }
  j.endArray();
  return j.str();
}

// The case's plan as its seed draws it, for a case that produced no result itself.
std::string plannedFaultsJson(const CampaignCase& c) {
  try {
    LoadOptions lo;
    lo.seed = c.seed;
    lo.overrides = c.overrides;
    return faultsJson(loadScenario(c.scenario_path, lo).faults);
  } catch (const std::exception&) {
    return "[]";
  }
}

// The result of a case that produced none itself (timeout, crash, bad exit).
std::string brokenResult(const CampaignCase& c, const std::string& status, const std::string& error,
                         const std::string& stderr_tail, const std::string& log, double wall_s) {
  JsonWriter j;
  j.begin();
  caseHeader(j, c);
  j.field("status", status);
  j.field("passed", false);
  j.key("variations");
  j.raw("{}");
  j.key("faults");
  j.raw(plannedFaultsJson(c));
  j.key("criteria");
  j.raw("[]");
  j.field("error", error);
  j.field("stderr_tail", stderr_tail);
  j.key("log");
  if (log.empty()) j.raw("null"); else j.value(log);
  j.key("log_hash");
  j.raw("null");
  j.field("reproduce", reproduceCommand(c));
  j.field("wall_time_s", wall_s);
  j.key("build");
  j.raw(campaignBuild());
  j.end();
  return j.str();
}

std::string tail(const std::string& text, std::size_t max_bytes = 2000) {
  if (text.size() <= max_bytes) return text;
  std::string t = text.substr(text.size() - max_bytes);
  const std::size_t nl = t.find('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// --- the results folder ------------------------------------------------------

std::string idOf(const std::string& line, std::string* why = nullptr);

struct Results {
  std::vector<std::string> lines;         // in completion order
  std::map<std::string, std::size_t> by_id;
  void add(const std::string& id, const std::string& line) {
    if (by_id.count(id)) {
      lines[by_id[id]] = line;
      return;
    }
    by_id[id] = lines.size();
    lines.push_back(line);
  }
  void remove(const std::string& id) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) return;
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(it->second));
    by_id.clear();
    for (std::size_t i = 0; i < lines.size(); ++i) by_id[idOf(lines[i])] = i;
  }
};

std::string idOf(const std::string& line, std::string* why) {
  const auto v = parseJson(line, why);
  if (!v || v->type != JsonValue::Type::Object) return "";
  const std::string id = v->str("id");
  if (id.empty() && why) *why = "no \"id\"";
  return v->get("status") ? id : "";
}

// results.jsonl (a last line without its newline is an interrupted write and
// is dropped), then every case file not in it yet.
Results readResults(const Campaign& c, const std::string& dir) {
  Results r;
  std::set<std::string> known;
  for (const CampaignCase& k : c.cases) known.insert(k.id);
  for (const ResultLine& line : readResultsFile((fs::path(dir) / "results.jsonl").string()))
    if (known.count(line.value.str("id"))) r.add(line.value.str("id"), line.text);
  for (const CampaignCase& k : c.cases) {
    if (r.by_id.count(k.id)) continue;
    const std::string file = casePath(dir, k.id);
    if (!fs::exists(file)) continue;
    std::string line = readFile(file);
    while (!line.empty() && line.back() == '\n') line.pop_back();
    const auto v = parseJson(line);
    if (!v || v->str("id") != k.id || !v->get("status")) continue;
    // Finished after its supervisor was killed: the run's own time stands in for the process's.
    if (!v->get("wall_time_s")) line = line.substr(0, line.size() - 1) + ",\"wall_time_s\":" + jsonNumber(v->num("run_wall_time_s")) + "}";
    r.add(k.id, line);
    std::error_code ec;
    if (fs::exists(stderrPath(dir, k.id)) && fs::file_size(stderrPath(dir, k.id), ec) == 0) fs::remove(stderrPath(dir, k.id), ec);
  }
  return r;
}

void writeResults(const std::string& dir, const Results& r) {
  std::string text;
  for (const std::string& l : r.lines) text += l + "\n";
  writeFileAtomically((fs::path(dir) / "results.jsonl").string(), text);
}

// DIR/campaign.json: which inputs the results belong to, and which builds made them.
std::string stateJson(const Campaign& c, const std::vector<std::string>& builds) {
  JsonWriter j;
  j.begin();
  j.field("name", c.name);
  j.field("campaign_file", c.path);
  j.field("inputs_hash", c.inputs_hash);
  j.field("requirements", c.requirements);
  j.field("cases", static_cast<std::uint64_t>(c.cases.size()));
  j.key("builds");
  j.beginArray();
  for (const std::string& b : builds) j.raw(b);
  j.endArray();
  j.end();
  return j.str() + "\n";
}

// One campaign at a time in a folder: an exclusive lock on DIR/.lock, held until exit.
bool lockFolder(const std::string& dir, std::string* holder) {
  const std::string path = (fs::path(dir) / ".lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buf[64] = {};
    if (::read(fd, buf, sizeof buf - 1) > 0) *holder = buf;
    ::close(fd);
    return false;
  }
  const std::string pid = "pid " + std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) == 0 && ::write(fd, pid.data(), pid.size()) < 0) *holder = "";
  return true;  // fd stays open: the lock lives as long as this process
}

// --- one case, in its own process -------------------------------------------

std::vector<std::string> childArgs(const CampaignOptions& o, const std::string& mode, const std::string& id) {
  std::vector<std::string> a = {o.self, "campaign"};
  if (o.goldens) {
    a.insert(a.end(), {"--goldens", "--manifest", o.campaign_arg});
  } else {
    a.push_back(o.campaign_arg);
  }
  a.insert(a.end(), {"-o", o.dir, mode, id, "--keep-logs", o.keep_logs, "-j", std::to_string(o.jobs)});
  return a;
}

// Child processes running cases: started, watched against their deadline,
// and turned into result lines (their own, or timeout / error).
class CaseProcesses {
 public:
  explicit CaseProcesses(const CampaignOptions& o) : o_(o) {}
  ~CaseProcesses() {
    for (const auto& [pid, r] : running_) {
      kill(-pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }

  void start(const CampaignCase& k) {
    const std::string err = stderrPath(o_.dir, k.id);
    std::remove(casePath(o_.dir, k.id).c_str());
    SpawnOptions so;
    so.error = err;
    // This very binary, not what the path holds now: a rebuild during a campaign
    // must not split its cases between two builds, nor catch the linker writing the file.
    so.self = true;
    const pid_t pid = spawnChild(childArgs(o_, "--run-case", k.id), so);
    const double now = Profiler::nowMs();
    running_[pid] = {&k, now, now + k.timeout_s * 1e3};
  }

  std::size_t running() const { return running_.size(); }

  // Waits up to `wait_ms` for cases to end; returns the ended cases' result lines.
  std::vector<std::pair<std::string, std::string>> reap(double wait_ms) {
    std::vector<std::pair<std::string, std::string>> done;
    const double until = Profiler::nowMs() + wait_ms;
    while (true) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid > 0 && running_.count(pid)) {
        const Run r = running_[pid];
        running_.erase(pid);
        done.emplace_back(r.k->id, finished(*r.k, status, (Profiler::nowMs() - r.start) * 1e-3, false));
        continue;
      }
      const double now = Profiler::nowMs();
      for (auto it = running_.begin(); it != running_.end();) {
        if (now < it->second.deadline) {
          ++it;
          continue;
        }
        kill(-it->first, SIGKILL);
        waitpid(it->first, &status, 0);
        done.emplace_back(it->second.k->id, finished(*it->second.k, status, (now - it->second.start) * 1e-3, true));
        it = running_.erase(it);
      }
      if (!done.empty() || running_.empty() || now >= until) return done;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

 private:
  struct Run {
    const CampaignCase* k;
    double start, deadline;
  };

  std::string finished(const CampaignCase& k, int status, double wall_s, bool timed_out) {
    const std::string file = casePath(o_.dir, k.id), err = stderrPath(o_.dir, k.id);
    const std::string log = fs::exists(logPath(o_.dir, k.id)) && o_.keep_logs != "none" ? logPath(o_.dir, k.id) : "";
    if (o_.keep_logs == "none") std::remove(logPath(o_.dir, k.id).c_str());
    const std::string stderr_text = readFile(err);
    std::string line;
    if (timed_out) {
      char what[96];
      std::snprintf(what, sizeof what, "timed out after %.1f s (the case's limit)", k.timeout_s);
      line = brokenResult(k, "timeout", what, tail(stderr_text), log, wall_s);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(file)) {
      line = readFile(file);
      while (!line.empty() && line.back() == '\n') line.pop_back();
      if (idOf(line) != k.id) line = brokenResult(k, "error", "the case wrote a result that cannot be read", tail(stderr_text), log, wall_s);
      else line = line.substr(0, line.size() - 1) + ",\"wall_time_s\":" + jsonNumber(wall_s) + "}";
    } else {
      const std::string what = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"
                                                   : "exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
      line = brokenResult(k, "error", what, tail(stderr_text), log, wall_s);
    }
    writeFileAtomically(file, line + "\n");
    std::error_code ec;
    if (stderr_text.empty() || line.find("\"status\":\"error\"") == std::string::npos) fs::remove(err, ec);
    return line;
  }

  const CampaignOptions& o_;
  std::map<pid_t, Run> running_;
};

std::string clock(double s) {
  char buf[32];
  const long t = std::lround(s);
  std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

}  // namespace

std::vector<ResultLine> readJsonLinesFile(const std::string& path, const std::string& what, const std::string& name_key,
                                          const std::vector<std::string>& present) {
  std::vector<ResultLine> out;
  if (!fs::exists(path)) return out;
  const std::string text = readFile(path);
  std::size_t start = 0, line_no = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    ++line_no;
    if (nl == std::string::npos) break;  // torn tail
    std::string line = text.substr(start, nl - start);
    start = nl + 1;
    std::string why;
    auto v = parseJson(line, &why);
    if (v && v->type == JsonValue::Type::Object) {
      if (v->str(name_key).empty()) why = "no \"" + name_key + "\"";
      for (const std::string& key : present)
        if (why.empty() && !v->get(key)) why = "no " + key;
    }
    if (!v || v->type != JsonValue::Type::Object || !why.empty())
      throw ResultsError(path + ":" + std::to_string(line_no) + ": not a " + what + " (" + (why.empty() ? "not an object" : why) + ")");
    out.push_back({std::move(line), std::move(*v)});
  }
  return out;
}

std::vector<ResultLine> readResultsFile(const std::string& path) { return readJsonLinesFile(path, "case result", "id", {"status"}); }

int runCampaignCase(const Campaign& c, const CampaignOptions& o, const std::string& id) {
  const CampaignCase* k = nullptr;
  for (const CampaignCase& x : c.cases)
    if (x.id == id) k = &x;
  if (!k) {
    std::cerr << "terrace campaign: no case '" << id << "' in " << (c.path.empty() ? "the golden manifest" : c.path) << "\n";
    return kBadInput;
  }
  fs::create_directories(fs::path(o.dir) / "cases");
  fs::create_directories(fs::path(o.dir) / "logs");
  RunRequest rq;
  rq.scenario_path = k->scenario_path;
  rq.load.seed = k->seed;
  rq.load.overrides = k->overrides;
  rq.duration_s = k->duration_s;
  rq.record = logPath(o.dir, k->id);
  // Cases run side by side share the cores already.
  rq.concurrency = o.jobs > 1 ? Concurrency::None : Concurrency::All;
  RunResult r;
  // The run itself: loading, setup, the loop, the log, and tearing the simulation down.
  const double run_start = Profiler::nowMs();
  try {
    r = runScenario(rq);
  } catch (const RunError& e) {
    std::cerr << "terrace campaign: " << k->id << ": " << e.what() << "\n";
    return e.exit_code;
  }
  const double run_wall_s = (Profiler::nowMs() - run_start) * 1e-3;
  bool passed = r.passed;
  std::string verify;
  if (!k->golden.empty()) {
    std::ostringstream report;
    int code = kBadResults;
    try {
      const auto log = LogFile::load(rq.record);
      const auto golden = LogFile::load(k->golden);
      const Manifest m = loadManifest((fs::path(k->golden).parent_path() / "MANIFEST.yaml").string());
      const GoldenEntry* e = m.find(fs::path(k->golden).filename().string());
      code = verifyLogs(*log, *golden, e ? e->tolerances : defaultTolerances(), e ? e->replay_tolerances : defaultReplayTolerances(),
                        "auto", report);
    } catch (const std::exception& e) {
      report << "verify: " << e.what() << "\n";
    }
    std::string text = report.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    verify = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    passed = passed && code == kOk;
  }
  if (!c.judge_criteria) passed = true;
  std::string requirements;
  if (!c.requirements.empty()) {
    try {
      const auto log = LogFile::load(rq.record);
      const std::vector<RequirementResult> results = checkRequirements(*log, loadRequirements(c.requirements));
      for (const RequirementResult& v : results) passed = passed && v.verdict != Verdict::kFail;
      requirements = requirementsJson(results);
    } catch (const std::exception& e) {
      std::cerr << "terrace campaign: " << k->id << ": requirements: " << e.what() << "\n";
      passed = false;
      requirements = "[]";
    }
  }
  const bool keep = o.keep_logs == "all" || (o.keep_logs == "failed" && !passed);
  if (!keep) std::remove(rq.record.c_str());
  JsonWriter j;
  j.begin();
  caseHeader(j, *k);
  j.field("status", passed ? "passed" : "failed");
  j.field("passed", passed);
  j.key("variations");
  j.raw(variationsJson(r.scenario.variations));
  j.key("faults");
  j.raw(faultsJson(r.scenario.faults));
  j.key("criteria");
  j.raw(criteriaJson(r.criteria));
  if (!requirements.empty()) {
    j.key("requirements");
    j.raw(requirements);
  }
  if (!k->golden.empty()) {
    j.field("golden", k->golden);
    j.field("verify", verify);
  }
  j.key("summary");
  j.raw(r.summary_json);
  j.key("log");
  if (keep) j.value(rq.record); else j.raw("null");
  j.field("log_hash", r.hash);
  j.field("run_wall_time_s", run_wall_s);  // wall_time_s (the process) minus this is the campaign's overhead
  j.field("reproduce", reproduceCommand(*k));
  j.key("build");
  j.raw(buildJson(r.build));
  j.end();
  writeFileAtomically(casePath(o.dir, k->id), j.str() + "\n");
  return kOk;
}

int superviseCampaignCase(const Campaign& c, const CampaignOptions& o, const std::string& id) {
  for (const CampaignCase& k : c.cases) {
    if (k.id != id) continue;
    fs::create_directories(fs::path(o.dir) / "cases");
    fs::create_directories(fs::path(o.dir) / "logs");
    CaseProcesses sup(o);
    sup.start(k);
    while (sup.running() > 0) sup.reap(1e9);
    return kOk;
  }
  std::cerr << "terrace campaign: no case '" << id << "' in " << (c.path.empty() ? "the golden manifest" : c.path) << "\n";
  return kBadInput;
}

int runCampaign(const Campaign& c, const CampaignOptions& o) {
  std::error_code ec;
  fs::create_directories(fs::path(o.dir) / "cases", ec);
  fs::create_directories(fs::path(o.dir) / "logs", ec);
  if (ec) {
    std::cerr << "terrace campaign: cannot create " << o.dir << ": " << ec.message() << "\n";
    return kBadInput;
  }
  std::string holder;
  if (!lockFolder(o.dir, &holder)) {
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    std::cerr << "terrace campaign: another campaign is running in " << o.dir << (holder.empty() ? "" : " (" + holder + ")")
              << "; wait for it, or use another -o folder\n";
    return kBadInput;
  }
  // The results belong to one set of inputs and one build.
  const std::string state_path = (fs::path(o.dir) / "campaign.json").string();
  std::vector<std::string> builds;
  if (fs::exists(state_path) && !o.restart) {
    const auto state = parseJson(readFile(state_path));
    if (!state) {
      std::cerr << "terrace campaign: " << state_path << ": unreadable\n";
      return kBadResults;
    }
    if (state->str("inputs_hash") != c.inputs_hash) {
      std::cerr << "terrace campaign: " << o.dir << " holds results of other inputs (the campaign, scenario, requirements or robot "
                << "files changed since: inputs hash " << state->str("inputs_hash") << ", now " << c.inputs_hash
                << "); rerun with --restart to discard them, or use another -o folder\n";
      return kBadInput;
    }
    bool known = false;
    std::string before;
    if (const JsonValue* bs = state->get("builds"))
      for (const JsonValue& b : bs->items) {
        JsonWriter w;
        w.begin();
        for (const char* k : {"version", "commit"}) w.field(k, b.str(k));
        w.field("dirty", b.flag("dirty"));
        for (const char* k : {"fingerprint", "binary"}) w.field(k, b.str(k));
        w.end();
        builds.push_back(w.str());
        known = known || w.str() == campaignBuild();
        before = b.str("commit") + (b.flag("dirty") ? "-dirty" : "") + " binary " + b.str("binary");
      }
    if (!builds.empty() && !known && !o.allow_mixed_builds) {
      std::cerr << "terrace campaign: " << o.dir << " holds results of another build (" << before << "; this one is "
                << thisBuild(buildFingerprint()).text() << "): rerun with --restart to discard them, or --allow-mixed-builds "
                << "to add this build's results beside them (both are recorded)\n";
      return kBadInput;
    }
  }
  if (o.restart) {
    fs::remove_all(fs::path(o.dir) / "cases", ec);
    fs::remove_all(fs::path(o.dir) / "logs", ec);
    fs::remove(fs::path(o.dir) / "results.jsonl", ec);
    fs::remove(fs::path(o.dir) / "junit.xml", ec);
    fs::remove(fs::path(o.dir) / "margins.jsonl", ec);
    fs::create_directories(fs::path(o.dir) / "cases", ec);
    fs::create_directories(fs::path(o.dir) / "logs", ec);
  }
  if (std::find(builds.begin(), builds.end(), campaignBuild()) == builds.end()) builds.push_back(campaignBuild());
  writeFileAtomically(state_path, stateJson(c, builds));

  Results results;
  try {
    results = readResults(c, o.dir);
  } catch (const ResultsError& e) {
    std::cerr << "terrace campaign: " << e.what() << "\n";
    return kBadResults;
  }
  if (o.retry == "errors") {
    // The cases that did not give a verdict (an error, a timeout) run again; verdicts stand.
    std::size_t dropped = 0;
    for (const CampaignCase& k : c.cases) {
      const auto it = results.by_id.find(k.id);
      if (it == results.by_id.end()) continue;
      const auto v = parseJson(results.lines[it->second]);
      const std::string st = v ? v->str("status") : "error";
      if (st != "error" && st != "timeout") continue;
      results.remove(k.id);
      fs::remove(casePath(o.dir, k.id), ec);
      ++dropped;
    }
    std::cout << "campaign: --retry errors: " << dropped << " case(s) without a verdict run again\n";
  }
  std::vector<const CampaignCase*> todo;
  for (const CampaignCase& k : c.cases)
    if (!results.by_id.count(k.id)) todo.push_back(&k);
  const std::size_t total = c.cases.size();
  const std::size_t skipped = total - todo.size();
  // Longest first, so -j N does not end with one long case on one core.
  std::stable_sort(todo.begin(), todo.end(), [](const CampaignCase* a, const CampaignCase* b) { return a->length_s > b->length_s; });

  if (o.slurm && !o.collect && !todo.empty()) {
    const std::string job = activeSlurmJob(o.dir);
    if (job.empty()) return submitSlurm(c, o, todo);
    std::cout << "campaign: Slurm job " << job << " is still running; collecting the cases that finished\n";
  }
  if (o.collect || o.slurm) {
    writeResults(o.dir, results);
    writeJunit(c, o.dir, results.lines);
    printTable(c, results.lines, std::cout);
    if (results.lines.size() < total) {
      std::cout << "campaign: " << total - results.lines.size() << " of " << total << " cases have no result yet\n";
      return kFailed;
    }
    return allCasesPassed(results.lines) ? kOk : kFailed;
  }

  if (skipped > 0) std::cout << "campaign: " << skipped << " of " << total << " cases already have results in " << o.dir << "\n";
  const bool tty = isatty(STDOUT_FILENO);
  CaseProcesses sup(o);
  std::size_t next = 0, finished = 0, n_pass = 0, n_fail = 0, n_err = 0;
  const auto count = [&](const std::optional<JsonValue>& v) {
    const std::string st = v ? v->str("status") : "error";
    (st == "passed" ? n_pass : st == "failed" ? n_fail : n_err)++;
    return st;
  };
  for (const std::string& l : results.lines) count(parseJson(l));
  const double t0 = Profiler::nowMs();
  double last_write = t0;
  std::string changed;  // an input file edited while the campaign runs: no case starts after it
  while ((next < todo.size() && changed.empty()) || sup.running() > 0) {
    while (next < todo.size() && changed.empty() && sup.running() < static_cast<std::size_t>(std::max(1, o.jobs))) {
      changed = changedInputFile(c);
      if (changed.empty()) sup.start(*todo[next++]);
    }
    for (const auto& [id, line] : sup.reap(tty ? 250 : 1e9)) {
      results.add(id, line);
      ++finished;
      const auto v = parseJson(line);
      const std::string st = count(v);
      if (!tty)
        std::printf("[%zu/%zu] %s %s %.1f s\n", skipped + finished, total, id.c_str(), st.c_str(), v ? v->num("wall_time_s") : 0.0);
    }
    // results.jsonl is replaced, never appended in place: a kill leaves the
    // old file or the new one (and the case files hold what it lacks).
    if (Profiler::nowMs() - last_write > 1000 || (next >= todo.size() && sup.running() == 0)) {
      writeResults(o.dir, results);
      last_write = Profiler::nowMs();
    }
    if (tty) {
      const double el = (Profiler::nowMs() - t0) * 1e-3;
      const double left = finished > 0 ? el / finished * (todo.size() - finished) : 0.0;
      std::printf("\r[campaign] %zu/%zu done · %zu passed · %zu failed · %zu error · %s elapsed · ~%s left   ", skipped + finished,
                  total, n_pass, n_fail, n_err, clock(el).c_str(), clock(left).c_str());
      std::fflush(stdout);
    }
    std::fflush(stdout);
  }
  if (tty) std::printf("\n");
  writeResults(o.dir, results);
  writeJunit(c, o.dir, results.lines);
  if (changed.empty()) changed = changedInputFile(c);  // edited while the last cases ran
  if (!changed.empty()) {
    std::cerr << "terrace campaign: " << changed << " changed while the campaign ran: " << todo.size() - next
              << " case(s) not started; the " << finished << " run now may have read either version. The results are kept in "
              << o.dir << "; restore the file to resume, or rerun with --restart\n";
    return kBadInput;
  }
  if (total > 0) {
    printTable(c, results.lines, std::cout);
    std::printf("campaign: %zu cases in %.1f s (%zu run now, -j %d); results in %s/results.jsonl, %s/junit.xml\n", total,
                (Profiler::nowMs() - t0) * 1e-3, todo.size(), o.jobs, o.dir.c_str(), o.dir.c_str());
  }
  const bool margins_ok = runMargins(c.margins, o.dir, c.requirements, o.jobs);
  if (!c.margins.empty()) std::printf("campaign: %zu margins in %s/margins.jsonl\n", c.margins.size(), o.dir.c_str());
  return (total == 0 || allCasesPassed(results.lines)) && margins_ok ? kOk : kFailed;  // a margins-only campaign has no case
}

}  // namespace terrace
