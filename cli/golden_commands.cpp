// terrace golden update · golden materialize · fsck: the golden folder and the integrity of logs.
#include <xxhash.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "bisect/commit_build.hpp"
#include "cli/commands.hpp"
#include "logs/log_file.hpp"
#include "logs/manifest.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;

int goldenUpdateCommand(const GoldenUpdateOptions& o) {
  if (o.reason.empty()) {
    std::cerr << "terrace golden update: --reason is required (say why behaviour changed)\n";
    return kExitBadInput;
  }
  if (o.duration_s && (!(*o.duration_s > 0) || *o.duration_s > 3600)) {
    std::cerr << "terrace golden update: --duration must be in (0, 3600] s\n";
    return kExitBadInput;
  }
  // A golden says which sources made it: a commit, or a dirty one with the hash of its diff.
  const Fingerprint fp = buildFingerprint();
  const BuildIdentity build = buildIdentity(fp);
  std::string dirty_diff;
  try {
    const std::string top = repositoryTop(".");
    const std::string changes = gitMust(top, {"status", "--porcelain", "--untracked-files=no", "--", ".", ":!golden"}, "git status");
    if ((build.dirty || !changes.empty()) && !o.allow_dirty) {
      std::cerr << "terrace golden update: " << (changes.empty() ? "this terrace was built from uncommitted changes"
                                                                  : "the tree has uncommitted changes outside golden/:\n" + changes)
                << "\ncommit them first (a golden names the commit that made it), or pass --allow-dirty (the manifest then "
                   "records the diff's hash)\n";
      return kExitBadInput;
    }
    if (build.dirty || !changes.empty()) {
      const std::string diff = gitMust(top, {"diff", "HEAD", "--", ".", ":!golden"}, "git diff");
      char h[17];
      std::snprintf(h, sizeof h, "%016llx", static_cast<unsigned long long>(XXH3_64bits(diff.data(), diff.size())));
      dirty_diff = h;
    }
  } catch (const BuildError& e) {
    if (!o.allow_dirty) {
      std::cerr << "terrace golden update: " << e.what() << " (outside a git repository: --allow-dirty)\n";
      return kExitBadInput;
    }
  }
  Manifest manifest;
  try {
    manifest = loadManifest((fs::path(o.dir) / "MANIFEST.yaml").string());
  } catch (const std::exception& e) {
    std::cerr << "terrace golden update: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<std::string> scenarios = o.scenarios;
  if (scenarios.empty())
    for (const auto& e : manifest.entries) scenarios.push_back(e.scenario);
  if (scenarios.empty()) {
    std::cerr << "terrace golden update: no scenarios given and " << manifest.path << " lists none\n";
    return kExitBadInput;
  }
  // Validate every scenario before touching any golden file.
  std::vector<Scenario> parsed;
  for (const auto& s : scenarios) {
    try {
      parsed.push_back(loadScenario(s));
    } catch (const std::exception& e) {
      std::cerr << "terrace golden update: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const std::string commit = build.commit + (build.dirty || !dirty_diff.empty() ? "-dirty" : "");
  bool manifest_changed = false;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string name = parsed[i].name + ".mcap";
    const std::string final_path = (fs::path(o.dir) / name).string();
    const std::string tmp = final_path + ".tmp";
    const GoldenEntry* old = manifest.find(name);
    const double duration = o.duration_s ? *o.duration_s : old && old->duration_s > 0 ? old->duration_s : 0.0;
    RunRequest rq;
    rq.scenario_path = scenarios[i];
    rq.record = tmp;
    rq.recorder.zstd_level = 19;
    const std::vector<std::string> digest_only = o.full          ? std::vector<std::string>{}
                                                 : o.digest_only ? *o.digest_only
                                                 : old           ? old->digest_only
                                                                 : std::vector<std::string>{};
    rq.recorder.digest_only = digest_only;
    if (duration > 0) rq.duration_s = duration;
    RunResult r;
    int exit_code = kExitOk;
    try {
      r = runScenario(rq);
    } catch (const RunError& e) {
      std::cerr << "terrace golden update: " << scenarios[i] << ": " << e.what() << "\n";
      exit_code = e.exit_code;
    }
    const auto check = exit_code == kExitOk ? LogFile::load(tmp) : nullptr;
    if (!check || !check->complete()) {
      std::remove(tmp.c_str());
      std::cerr << "terrace golden update: " << scenarios[i] << ": run failed; " << final_path << " left as it was\n";
      return exit_code == kExitOk ? kExitBadLog : exit_code;
    }
    // The same behaviour keeps its file, its reason and its history: a golden
    // is rewritten only when its log hash changed (or its file is missing).
    const bool same = old && old->hash == r.hash && old->seed == r.scenario.seed && old->duration_s == duration &&
                      old->scenario == scenarios[i] && old->digest_only == digest_only && fs::exists(final_path);
    if (same) {
      std::remove(tmp.c_str());
      std::cout << "golden update: " << final_path << " unchanged (hash " << r.hash << ")\n";
      continue;
    }
    if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
      std::cerr << "terrace golden update: cannot move " << tmp << " to " << final_path << "\n";
      return kExitBadInput;
    }
    GoldenEntry* e = manifest.find(name);
    if (!e) {
      manifest.entries.push_back(GoldenEntry{});
      e = &manifest.entries.back();
      e->tolerances = defaultTolerances();
      e->replay_tolerances = defaultReplayTolerances();
    }
    e->scenario = scenarios[i];
    e->log = name;
    e->seed = r.scenario.seed;
    e->duration_s = duration;
    e->hash = r.hash;
    e->messages = r.messages;
    e->commit = commit;
    e->dirty_diff = dirty_diff;
    e->platform = r.platform;
    e->reason = o.reason;
    e->digest_only = digest_only;
    manifest_changed = true;
    std::cout << "golden update: " << final_path << " rewritten (hash " << r.hash << ", " << r.messages << " messages, "
              << fs::file_size(final_path) << " bytes)\n";
  }
  if (!manifest_changed) return kExitOk;
  try {
    saveManifest(manifest);
  } catch (const std::exception& e) {
    std::cerr << "terrace golden update: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

namespace {

// A full log of the golden's case recorded by `bin` (empty: this process) into `tmp`; its audited hash, or "" with `why`.
std::string recordCase(const GoldenEntry& e, const std::string& scenario, const std::string& bin, const std::string& tmp,
                       std::string* why) {
  std::remove(tmp.c_str());
  if (bin.empty()) {
    RunRequest rq;
    rq.scenario_path = scenario;
    rq.load.seed = e.seed;
    if (e.duration_s > 0) rq.duration_s = e.duration_s;
    rq.record = tmp;
    try {
      runScenario(rq);
    } catch (const RunError& err) {
      *why = err.what();
      return "";
    }
  } else {
    std::vector<std::string> args = {bin, "run", scenario, "--seed", std::to_string(e.seed), "--record", tmp, "--quiet"};
    if (e.duration_s > 0) args.insert(args.end(), {"--duration", std::to_string(e.duration_s)});
    RunChildOptions ro;
    ro.timeout_s = 3600;
    const ChildResult r = runChild(args, ro);
    if (r.code != 0 && r.code != 1) {
      *why = "its run " + r.describe() + ": " + trimmed(r.out).substr(0, 300);
      return "";
    }
  }
  const auto log = LogFile::load(tmp, false);
  if (!log->complete()) {
    *why = log->problem().describe(tmp);
    return "";
  }
  return log->hash();
}

}  // namespace

int goldenMaterializeCommand(const GoldenMaterializeOptions& o) {
  catchInterrupts();
  Manifest manifest;
  try {
    manifest = loadManifest((fs::path(o.dir) / "MANIFEST.yaml").string());
  } catch (const std::exception& e) {
    std::cerr << "terrace golden materialize: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string name = o.name.size() > 5 && o.name.compare(o.name.size() - 5, 5, ".mcap") == 0 ? o.name : o.name + ".mcap";
  const GoldenEntry* e = manifest.find(fs::path(name).filename().string());
  if (!e) {
    std::cerr << "terrace golden materialize: " << manifest.path << " has no golden '" << name << "'\n";
    return kExitBadInput;
  }
  const std::string out = o.output.empty() ? "out/materialized/" + e->log : o.output;
  std::error_code ec;
  if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path(), ec);
  const std::string tmp = out + ".tmp";
  std::string why;
  // This build first: when it gives the golden's hash, its log is the golden's, bit for bit.
  const std::string mine = recordCase(*e, e->scenario, "", tmp, &why);
  if (mine == e->hash) {
    fs::rename(tmp, out, ec);
    std::cout << "golden materialize: " << out << " (hash " << mine << ", recorded by this build)\n";
    return ec ? kExitInternal : kExitOk;
  }
  std::cout << "golden materialize: this build gives " << (mine.empty() ? why : "hash " + mine) << ", the golden " << e->hash
            << "; re-recording with the golden's commit " << e->commit << "\n";
  if (e->commit.empty() || e->commit == "unknown" || e->commit.find("-dirty") != std::string::npos) {
    std::remove(tmp.c_str());
    std::cerr << "terrace golden materialize: " << e->log << " was made by '" << e->commit
              << "', whose sources are not a commit: nothing else can re-record it\n";
    return kExitDiffers;
  }
  try {
    const std::string top = repositoryTop(".");
    CommitBuilds builds({top, o.work_dir.empty() ? defaultWorkDir(top, "materialize") : o.work_dir, o.jobs, o.build_timeout_s,
                         [](const std::string& s) { std::cout << "golden materialize: " << s << std::endl; }});
    const auto wt = builds.checkout(e->commit);
    const std::string bin = builds.binary(e->commit, *wt, &why);
    if (bin.empty()) {
      std::cerr << "terrace golden materialize: commit " << e->commit << " " << why << "\n";
      return kExitInternal;
    }
    const std::string theirs = recordCase(*e, (fs::path(wt->path()) / e->scenario).string(), bin, tmp, &why);
    if (theirs != e->hash) {
      std::remove(tmp.c_str());
      std::cerr << "terrace golden materialize: commit " << e->commit.substr(0, 12) << " gives "
                << (theirs.empty() ? why : "hash " + theirs) << ", not the golden's " << e->hash << "\n";
      return kExitDiffers;
    }
  } catch (const BuildError& err) {
    std::remove(tmp.c_str());
    std::cerr << "terrace golden materialize: " << err.what() << "\n";
    return err.exit_code;
  }
  fs::rename(tmp, out, ec);
  std::cout << "golden materialize: " << out << " (hash " << e->hash << ", recorded by commit " << e->commit.substr(0, 12) << ")\n";
  return ec ? kExitInternal : kExitOk;
}

namespace {

// One golden folder: its manifest against its files. Returns the worst exit code.
int fsckGoldenFolder(const std::string& dir) {
  const std::string mpath = (fs::path(dir) / "MANIFEST.yaml").string();
  Manifest m;
  try {
    m = loadManifest(mpath);
  } catch (const std::exception& e) {
    std::cout << "FAIL " << mpath << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  int rc = kExitOk;
  const auto bad = [&](const std::string& what) {
    std::cout << "FAIL " << what << "\n";
    rc = kExitBadLog;
  };
  std::set<std::string> listed;
  for (const GoldenEntry& e : m.entries) {
    listed.insert(e.log);
    const std::string path = (fs::path(dir) / e.log).string();
    if (!fs::exists(path)) {
      bad(path + ": in " + mpath + ", not on disk");
      continue;
    }
    const auto log = LogFile::load(path, false);
    if (!log->complete()) {
      bad(log->problem().describe(path));
      continue;
    }
    std::vector<std::string> wrong;
    if (log->hash() != e.hash) wrong.push_back("hash " + log->hash() + " != manifest " + e.hash);
    if (log->metadataValue("terrace.run", "seed") != std::to_string(e.seed))
      wrong.push_back("seed " + log->metadataValue("terrace.run", "seed") + " != manifest " + std::to_string(e.seed));
    if (log->metadataValue("terrace.run", "scenario_path") != e.scenario)
      wrong.push_back("scenario " + log->metadataValue("terrace.run", "scenario_path") + " != manifest " + e.scenario);
    if (e.duration_s > 0 && log->metadataValue("terrace.run", "duration_ns") != std::to_string(fromSeconds(e.duration_s)))
      wrong.push_back("duration_ns " + log->metadataValue("terrace.run", "duration_ns") + " != manifest's " + std::to_string(e.duration_s) + " s");
    if (e.messages && log->metadataValue("terrace.result", "message_count") != std::to_string(e.messages))
      wrong.push_back("messages " + log->metadataValue("terrace.result", "message_count") + " != manifest " + std::to_string(e.messages));
    if (fingerprintHash(log->platformKey()) != fingerprintHash(e.platform))
      wrong.push_back("fingerprint " + fingerprintHash(log->platformKey()) + " != manifest " + fingerprintHash(e.platform));
    if (!wrong.empty()) {
      std::string w;
      for (const auto& x : wrong) w += (w.empty() ? "" : "; ") + x;
      bad(path + ": does not match its manifest entry: " + w);
      continue;
    }
    std::cout << "ok   " << path << " (hash " << e.hash << ", fingerprint " << fingerprintHash(e.platform) << ")\n";
  }
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().extension() == ".mcap" && !listed.count(f.path().filename().string()))
      bad(f.path().string() + ": a golden log that " + mpath + " does not list");
  return rc;
}

}  // namespace

int fsckCommand(const std::vector<std::string>& paths) {
  int rc = kExitOk;
  std::size_t checked = 0;
  for (const std::string& p : paths) {
    int r = kExitOk;
    if (fs::is_directory(p)) {
      if (!fs::exists(fs::path(p) / "MANIFEST.yaml")) {
        std::cout << "FAIL " << p << ": a folder without MANIFEST.yaml (give its logs one by one)\n";
        r = kExitBadInput;
      } else {
        r = fsckGoldenFolder(p);
      }
    } else if (!fs::exists(p)) {
      std::cout << "FAIL " << p << ": no such file\n";
      r = kExitBadInput;
    } else {
      try {
        const auto log = LogFile::load(p, false);
        if (log->complete()) {
          std::cout << "ok   " << p << " (hash " << log->hash() << ", " << log->checkpoints().size() << " checkpoints recomputed; "
                    << signatureLine(*log) << ")\n";
        } else {
          std::cout << "FAIL " << log->problem().describe(p) << "\n";
          r = kExitBadLog;
        }
      } catch (const std::exception& e) {
        std::cout << "FAIL " << p << ": " << e.what() << "\n";
        r = kExitBadLog;
      }
    }
    ++checked;
    // The most telling code wins: a corrupt log over a bad path.
    if (r == kExitBadLog || (r != kExitOk && rc == kExitOk)) rc = r;
  }
  std::cout << "fsck: " << checked << " path(s), " << (rc == kExitOk ? "all sound" : "problems found (exit " + std::to_string(rc) + ")") << "\n";
  return rc;
}

}  // namespace terrace
