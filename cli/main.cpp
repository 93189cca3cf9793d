// terrace — deterministic record-and-replay verification for a perceptive MPC
// locomotion stack. One binary, subcommands; exit codes in cli/commands.hpp.
#include <CLI/CLI.hpp>

#include <malloc.h>

#include <iostream>

#include "campaign/margins.hpp"
#include "cli/commands.hpp"
#include "logs/fingerprint.hpp"
#include "logs/mcap/mcap.hpp"

namespace {

std::string versionText() {
  const terrace::Fingerprint fp = terrace::buildFingerprint();
  const terrace::BuildIdentity id = terrace::thisBuild(fp);
  std::string out = "terrace " + id.version + "\ncommit " + id.commit + (id.dirty ? " (dirty: uncommitted changes)" : "") +
                    "\nfingerprint " + id.fingerprint + " (XXH3-64 of the platform key; Mesa as before any rendering)" +
                    "\nbinary " + id.binary + " (XXH3-64 of this executable)";
  for (const auto& [k, v] : fp.platform) out += "\n  " + k + ": " + v;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  // Keep large blocks (map layers, 380 kB grid messages, ~20 per perception
  // update) in the heap instead of mmap()ing and unmapping each one: the page
  // faults cost two thirds of the perception task. Results never depend on
  // where memory comes from.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  using namespace terrace;
  CLI::App app{"terrace: deterministic record-and-replay verification harness"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText(), "print the version, the commit and the build fingerprint");
  app.footer(kExitCodeTable);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a scenario closed-loop on the logical clock");
  run_cmd->add_option("scenario", run.scenario, "scenario YAML file");
  run_cmd->add_option("--seed", run.seed, "override the scenario's seed")->check(CLI::Range(0.0, 9007199254740992.0));
  run_cmd->add_option("--duration", run.duration_s, "override the duration [s]");
  auto* run_set_opt = run_cmd->add_option("--set", run.sets, "KEY=VALUE: set a scenario key (YAML value), e.g. controller.kp=25 or commands[1].vx=0.6")
      ->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* run_fault_opt = run_cmd->add_option("--fault", run.faults,
                      "append a fault (YAML), e.g. '{type: push, start: 3, duration: 0.2, parameters: {force: [0, 100, 0]}}'")
      ->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--record", run.record, "write the MCAP log here");
  run_cmd->add_option("--summary-json", run.summary_json, "write the run summary as JSON here");
  run_cmd->add_option("--snapshot-at", run.snapshot_at_s, "save the full state at this logical time [s]");
  run_cmd->add_option("--snapshot", run.snapshot, "snapshot file for --snapshot-at");
  run_cmd->add_option("--resume", run.resume, "continue from a snapshot file");
  run_cmd->add_option("--compression", run.compression, "chunk compression")->check(CLI::IsMember({"zstd", "none"}));
  run_cmd->add_option("--zstd-level", run.zstd_level, "zstd level")->check(CLI::Range(1, 22));
  run_cmd->add_option("--digest-only", run.digest_only,
                      "TOPIC pattern ('*' wildcard): hash the channel's messages but write only per-window digests (a thinned log)")
      ->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_flag("--quiet", run.quiet, "no summary line, no progress");
  run_cmd->add_option("--concurrency", run.concurrency,
                      "all: the MPC and perception compute beside the clock, their loops split over two threads; loops: only "
                      "the split loops; none: one thread. The same log at every level")
      ->check(CLI::IsMember({"all", "loops", "none"}));
  run_cmd->add_flag("--serial", run.serial, "= --concurrency none");
  run_cmd->add_option("--sign", run.sign, "KEYFILE (terrace keygen): sign the recorded log when the run ends")->needs("--record");

  std::string log, golden, manifest, other, record;
  bool json = false;
  auto* verify_cmd = app.add_subcommand("verify", "check a log against a golden log");
  verify_cmd->add_option("log", log, "the log to judge (.mcap)")->required();
  verify_cmd->add_option("--golden", golden, "golden log")->required();
  verify_cmd->add_option("--manifest", manifest, "golden manifest (default: MANIFEST.yaml beside the golden log)");
  std::string verify_mode = "auto";
  verify_cmd->add_option("--mode", verify_mode,
                         "auto: bit for bit on the same build, else identical hashes or replay; exact; tolerance: closed-loop "
                         "logs within tolerances; replay: the golden's inputs through this build's stack")
      ->check(CLI::IsMember({"auto", "exact", "tolerance", "replay"}));

  auto* diff_cmd = app.add_subcommand("diff", "first tick, channel and field where two logs part");
  diff_cmd->add_option("a", log, "first log (.mcap)")->required();
  diff_cmd->add_option("b", other, "second log (.mcap)")->required();
  bool first_only = false;
  diff_cmd->add_flag("--first", first_only, "only the first divergence (no per-channel summary, which reads both logs whole)");

  auto* info_cmd = app.add_subcommand("info", "channels, counts, time span, fingerprint, hash, completeness");
  info_cmd->add_option("log", log, "a log (.mcap)")->required();
  info_cmd->add_flag("--json", json, "machine-readable output");

  ExportOptions ex;
  double export_time = 0;
  auto* export_cmd = app.add_subcommand("export", "one channel as CSV or JSON lines, or one grid layer as CSV or PNG");
  export_cmd->add_option("log", log, "a log (.mcap)")->required();
  export_cmd->add_option("--channel", ex.channel, "topic, e.g. /sim/ground_truth")->required();
  export_cmd->add_option("--format", ex.format, "csv or jsonl; with --layer csv or png")
      ->check(CLI::IsMember({"csv", "jsonl", "png"}));
  export_cmd->add_option("--output,-o", ex.output, "file (default: standard output; png needs one)");
  export_cmd->add_option("--layer", ex.layer, "a field of a foxglove.Grid channel, e.g. elevation on /perception/map");
  auto* export_time_opt =
      export_cmd->add_option("--time", export_time, "with --layer: the last grid at or before this log time [s] (default: the last)");

  auto* replay_cmd = app.add_subcommand("replay", "feed a log's recorded inputs and timing to the stack, check every output");
  replay_cmd->add_option("log", log, "a full (not thinned) log (.mcap)")->required();
  replay_cmd->add_option("--record", record, "write the replayed run as a new log");

  std::string requirements;
  auto* check_cmd = app.add_subcommand("check", "requirements (fault reactions with their bounds, latency budgets) against a log");
  check_cmd->add_option("log", log, "a log (.mcap)")->required();
  check_cmd->add_option("--requirements", requirements, "the requirements YAML, e.g. scenarios/requirements.yaml")->required();
  bool check_json = false;
  check_cmd->add_flag("--json", check_json, "print the verdicts as JSON (id, verdict, measured, bound, robustness, unit, clause, clauses, detail)");

  ReportCommandOptions rep;
  auto* report_cmd = app.add_subcommand("report", "one self-contained HTML report of a log or of a campaign folder");
  report_cmd->add_option("input", rep.input, "a log (.mcap) or a campaign results folder")->required();
  report_cmd->add_option("-o,--output", rep.output, "the HTML file to write")->required();
  report_cmd->add_option("--requirements", rep.requirements,
                         "requirements YAML to judge a log by (default: scenarios/requirements.yaml when it exists)");
  report_cmd->add_flag("--pdf", rep.pdf, "also print it to PDF (same name, .pdf) with headless Chromium");
  report_cmd->add_flag("!--no-images", rep.images, "skip the OSMesa views of the robot");

  BisectCommandOptions bis;
  std::uint64_t bisect_seed = 0;
  double bisect_duration = 0;
  auto* bisect_cmd = app.add_subcommand("bisect", "the first commit whose log of a scenario differs, and where its log parts from its parent's");
  bisect_cmd->add_option("scenario", bis.scenario, "scenario YAML (relative to the repository's top level)")->required();
  bisect_cmd->add_option("--good", bis.good, "a revision with the old behaviour")->required();
  bisect_cmd->add_option("--bad", bis.bad, "a later revision with the new behaviour")->required();
  auto* bisect_seed_opt = bisect_cmd->add_option("--seed", bisect_seed, "the run's seed (default: the scenario's)");
  auto* bisect_duration_opt = bisect_cmd->add_option("--duration", bisect_duration, "run only the first S seconds");
  bisect_cmd->add_option("--work", bis.work_dir, "worktrees, binaries and logs (default: ~/.cache/terrace/bisect/REPO)");
  bisect_cmd->add_option("-j,--jobs", bis.jobs, "processes at once (each build's jobs)")->check(CLI::Range(1, 256));
  bisect_cmd->add_option("--build-timeout", bis.build_timeout_s, "seconds a probed commit's build may take (then it is skipped)")
      ->check(CLI::PositiveNumber);
  bisect_cmd->add_option("--run-timeout", bis.run_timeout_s, "seconds a probed commit's run may take (then it is skipped)")
      ->check(CLI::PositiveNumber);

  MinimizeCommandOptions mini;
  std::uint64_t minimize_seed = 0;
  double minimize_duration = 0;
  auto* minimize_cmd = app.add_subcommand("minimize", "the smallest fault plan that still fails the case the same way (ddmin)");
  minimize_cmd->add_option("case", mini.case_name, "a scenario with a fault plan, or with --campaign a case id")->required();
  minimize_cmd->add_option("--campaign", mini.campaign, "the campaign file CASE belongs to");
  auto* minimize_seed_opt = minimize_cmd->add_option("--seed", minimize_seed, "the run's seed (default: the scenario's)");
  auto* minimize_duration_opt = minimize_cmd->add_option("--duration", minimize_duration, "the run's length [s]");
  minimize_cmd->add_option("--set", mini.sets, "KEY=VALUE scenario overrides, as for run")->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  minimize_cmd->add_option("--fault", mini.faults, "faults appended to the plan, as for run")->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  minimize_cmd->add_option("--criterion", mini.criterion, "the criterion name or requirement id that must keep failing (default: the first that fails)");
  minimize_cmd->add_option("--requirements", mini.requirements, "requirements YAML (its ids become criteria)");
  minimize_cmd->add_option("-o,--output", mini.output, "write the scenario with the minimal plan here");
  minimize_cmd->add_flag("--quiet", mini.quiet, "no line per run");
  minimize_cmd->add_option("--run-timeout", mini.run_timeout_s, "seconds a trial may take (then it counts as failing with 'timeout')")
      ->check(CLI::PositiveNumber);

  std::string fmea_dir, fmea_requirements;
  bool fmea_json = false;
  auto* fmea_cmd = app.add_subcommand("fmea", "a campaign's fault coverage: per fault type its detector, requirements, pass rate, worst latency and robustness");
  fmea_cmd->add_option("campaign_dir", fmea_dir, "a campaign results folder")->required();
  fmea_cmd->add_option("--requirements", fmea_requirements, "the requirements YAML (default: the campaign's)");
  fmea_cmd->add_flag("--json", fmea_json, "print the table as JSON");

  FalsifyCommandOptions fal;
  std::uint64_t falsify_seed = 0;
  auto* falsify_cmd = app.add_subcommand("falsify", "the drawn fault fields of a campaign cell that give a requirement its lowest robustness (NLopt)");
  falsify_cmd->add_option("campaign", fal.campaign, "a campaign file whose fault plan draws its fields")->required();
  falsify_cmd->add_option("--budget", fal.budget, "runs in all")->check(CLI::Range(1, 100000));
  falsify_cmd->add_option("--scenario", fal.scenario, "the cell's scenario name (needed when the campaign has several)");
  falsify_cmd->add_option("--variant", fal.variant, "the cell's variant");
  falsify_cmd->add_option("--plan", fal.plan, "the cell's fault plan");
  auto* falsify_seed_opt = falsify_cmd->add_option("--seed", falsify_seed, "the case's seed (default: the campaign's first)");
  falsify_cmd->add_option("--requirement", fal.requirement, "the requirement whose robustness to minimize (default: the least of all, normalized)");
  falsify_cmd->add_option("--algorithm", fal.algorithm, "direct (DIRECT-L, then BOBYQA), crs (CRS2, then BOBYQA) or random (the baseline)")
      ->check(CLI::IsMember({"direct", "crs", "random"}));
  falsify_cmd->add_option("--search-seed", fal.search_seed, "the search's own seed");
  falsify_cmd->add_flag("--first-failure", fal.first_failure, "stop at the first failing case");
  falsify_cmd->add_flag("--no-minimize", fal.no_minimize, "do not minimize the worst case's plan");
  falsify_cmd->add_flag("--no-course-variations", fal.no_course_variations, "search the fault plan's fields alone (the scenario's variations as its seed draws them)");
  falsify_cmd->add_option("--run-timeout", fal.run_timeout_s, "seconds a run may take")->check(CLI::PositiveNumber);
  falsify_cmd->add_flag("--json", fal.json, "print the result as JSON");
  falsify_cmd->add_flag("--quiet", fal.quiet, "no line per run");

  MarginCommandOptions mar;
  std::uint64_t margin_seed = 0;
  double margin_duration = 0;
  auto* margin_cmd = app.add_subcommand("margin", "the boundary value of one fault field where a case starts to fail (bisection)");
  margin_cmd->add_option("scenario", mar.scenario, "the scenario")->required();
  margin_cmd->add_option("--fault", mar.fault, "a fault type of the scenario's plan, or a fault as YAML (appended)")->required();
  margin_cmd->add_option("--param", mar.field, "the field to move: a parameter (NAME[i] for one element of a list), start or duration")->required();
  margin_cmd->add_option("--range", mar.range, "PASS FAIL: the end expected to pass, then the one expected to fail")->expected(2)->required();
  margin_cmd->add_option("--requirement", mar.requirement, "judge by this requirement (id) or criterion (name) failing (default: any criterion)");
  margin_cmd->add_option("--requirements", mar.requirements, "the requirements YAML (default with --requirement: the scenario folder's or its parent's requirements.yaml)");
  margin_cmd->add_option("--tol", mar.tolerance, "the bracket's width to stop at (default: 1 % of the range)")->check(CLI::PositiveNumber);
  auto* margin_seed_opt = margin_cmd->add_option("--seed", margin_seed, "the run's seed (default: the scenario's)");
  auto* margin_duration_opt = margin_cmd->add_option("--duration", margin_duration, "the run's length [s]");
  margin_cmd->add_option("--set", mar.sets, "KEY=VALUE scenario overrides, as for run")->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  margin_cmd->add_option("-j,--jobs", mar.jobs, "probes at once (each round splits the bracket into jobs + 1 parts)")->check(CLI::Range(1, 256));
  margin_cmd->add_option("--run-timeout", mar.run_timeout_s, "seconds a trial may take (then it counts as failing with 'timeout')")->check(CLI::PositiveNumber);
  margin_cmd->add_flag("--json", mar.json, "print the result as JSON");
  margin_cmd->add_flag("--quiet", mar.quiet, "no line per run");

  GoldenUpdateOptions gu;
  auto* golden_cmd = app.add_subcommand("golden", "golden log maintenance");
  golden_cmd->require_subcommand(1);
  auto* update_cmd = golden_cmd->add_subcommand(
      "update", "regenerate golden logs deliberately; only those whose log hash changed are rewritten");
  update_cmd->add_option("scenarios", gu.scenarios, "scenario files (default: every one in the manifest)");
  update_cmd->add_option("--reason", gu.reason, "why behaviour changed (recorded in the manifest)")->required();
  update_cmd->add_option("--dir", gu.dir, "golden folder");
  update_cmd->add_option("--duration", gu.duration_s,
                         "record only the first S seconds (kept in the manifest; default: the manifest's, else the scenario's)");
  update_cmd->add_option("--digest-only", gu.digest_only,
                         "TOPIC patterns the golden keeps as window digests, not bytes (kept in the manifest; default: the manifest's)")
      ->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  update_cmd->add_flag("--full", gu.full, "write every channel's messages (clears the manifest's digest_only)")
      ->excludes("--digest-only");
  update_cmd->add_flag("--allow-dirty", gu.allow_dirty,
                       "allow uncommitted changes outside golden/ (the manifest records the commit as dirty and the diff's hash)");
  GoldenMaterializeOptions gm;
  auto* materialize_cmd = golden_cmd->add_subcommand(
      "materialize", "re-record a golden's full log (every channel) from its scenario, seed and commit; checked by its hash");
  materialize_cmd->add_option("name", gm.name, "the golden (NAME or NAME.mcap, as in MANIFEST.yaml)")->required();
  materialize_cmd->add_option("--dir", gm.dir, "golden folder");
  materialize_cmd->add_option("-o,--output", gm.output, "where to write it (default: out/materialized/NAME.mcap)");
  materialize_cmd->add_option("--work", gm.work_dir, "worktrees and binaries (default: ~/.cache/terrace/materialize/REPO)");
  materialize_cmd->add_option("-j,--jobs", gm.jobs, "processes at once (the build's jobs)")->check(CLI::Range(1, 256));
  materialize_cmd->add_option("--build-timeout", gm.build_timeout_s, "seconds the commit's build may take")->check(CLI::PositiveNumber);

  std::vector<std::string> fsck_paths;
  auto* fsck_cmd = app.add_subcommand("fsck", "recompute the hash chains of logs and check golden folders against their manifests");
  fsck_cmd->add_option("paths", fsck_paths, "logs (.mcap) and golden folders (with MANIFEST.yaml)")->required();

  std::string key_path, signer, sign_output;
  auto* keygen_cmd = app.add_subcommand("keygen", "make an Ed25519 key pair for signing logs");
  keygen_cmd->add_option("-o,--output", key_path, "the secret key file (KEYFILE.pub beside it)")->required();
  keygen_cmd->add_option("--name", signer, "who signs, as verify and reports will show it")->required();
  auto* sign_cmd = app.add_subcommand("sign", "sign a log: its chain, fingerprint, run and result metadata and attachments");
  sign_cmd->add_option("log", log, "a complete log (.mcap)")->required();
  sign_cmd->add_option("--key", key_path, "the secret key file (terrace keygen)")->required();
  sign_cmd->add_option("-o,--output", sign_output, "write the signed log here (default: in place)");

  CalibrateOptions cal;
  auto* calibrate_cmd = app.add_subcommand("calibrate", "latency models per task from the measured compute in logs, for a scenario's timing.file");
  calibrate_cmd->add_option("logs", cal.logs, "logs recorded by terrace run (their terrace.profile records)")->required();
  calibrate_cmd->add_option("-o,--output", cal.output, "the timing file to write (YAML)")->required();
  calibrate_cmd->add_option("--scale", cal.scale, "multiply every latency (a slower target computer: 1.8)");
  calibrate_cmd->add_option("--task", cal.tasks, "a task to fit (repeatable; default cameras, perception, mpc, controller)")
      ->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  CampaignCommandOptions camp;
  auto* campaign_cmd = app.add_subcommand("campaign", "scenarios x variants x fault plans x seeds, each case in its own process");
  campaign_cmd->add_option("campaign", camp.file, "campaign YAML file (docs/CAMPAIGNS.md)");
  campaign_cmd->add_option("-o,--output", camp.dir, "results folder (resumable; required but for `campaign plan`)");
  double plan_target = 0.99, plan_confidence = 0.95;
  std::size_t plan_failures = 0;
  auto* plan_cmd = campaign_cmd->add_subcommand("plan", "how many cases a pass-rate claim needs (exact binomial bound)");
  plan_cmd->add_option("--target-rate", plan_target, "the pass rate to show, e.g. 0.99")->check(CLI::Range(0.0, 1.0))->required();
  plan_cmd->add_option("--confidence", plan_confidence, "one-sided confidence, e.g. 0.95")->check(CLI::Range(0.0, 1.0));
  plan_cmd->add_option("--failures", plan_failures, "failures the campaign may have and still show it (default 0)");
  std::string compare_a, compare_b;
  auto* compare_cmd = campaign_cmd->add_subcommand("compare", "pass rates per cell and margins of two campaign folders side by side; what got worse flagged");
  compare_cmd->add_option("dir_a", compare_a, "the reference results folder")->required();
  compare_cmd->add_option("dir_b", compare_b, "the results folder to judge")->required();
  campaign_cmd->add_option("-j,--jobs", camp.jobs, "cases run at once")->check(CLI::Range(1, 256));
  campaign_cmd->add_option("--keep-logs", camp.keep_logs, "which case logs to keep")->check(CLI::IsMember({"failed", "all", "none"}));
  campaign_cmd->add_flag("--restart", camp.restart, "discard the folder's results (needed when the inputs or the build changed)");
  campaign_cmd->add_flag("--allow-mixed-builds", camp.allow_mixed_builds,
                         "resume with another build: keep the earlier results, record both builds (each result names its own)");
  campaign_cmd->add_option("--retry", camp.retry, "errors: run again the cases whose result is an error or a timeout")
      ->check(CLI::IsMember({"errors"}));
  campaign_cmd->add_option("--sample", camp.sample, "run N cases: the first N of a fixed shuffle (resumable; a larger N extends it)")
      ->check(CLI::PositiveNumber);
  campaign_cmd->add_option("--sample-seed", camp.sample_seed, "the shuffle's seed (default 1)");
  campaign_cmd->add_flag("--goldens", camp.goldens, "every golden of the manifest, each log verified against its golden");
  campaign_cmd->add_option("--manifest", camp.manifest, "golden manifest for --goldens");
  campaign_cmd->add_flag("--slurm", camp.slurm, "submit the cases as a Slurm job array (DIR on a shared file system)");
  campaign_cmd->add_option("--partition", camp.partition, "Slurm partition");
  campaign_cmd->add_flag("--collect", camp.collect, "merge finished case results (after --slurm) into results.jsonl and junit.xml");
  campaign_cmd->add_option("--case", camp.one_case, "run one case under its timeout and write its result (Slurm array tasks)");
  campaign_cmd->add_option("--run-case", camp.run_case, "run one case in this process (what each case's child does)")
      ->group("");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (*run_cmd) {
      for (const CLI::Option* opt : run_cmd->parse_order())
        if (opt == run_set_opt || opt == run_fault_opt) run.override_order += opt == run_set_opt ? 's' : 'f';
      if (run.scenario.empty() == run.resume.empty()) {
        std::cerr << "terrace run: give a SCENARIO or --resume FILE (one of them)\n";
        return kExitBadInput;
      }
      return runCommand(run);
    }
    if (*verify_cmd) return verifyCommand(log, golden, manifest, verify_mode);
    if (*diff_cmd) return diffCommand(log, other, first_only);
    if (*info_cmd) return infoCommand(log, json);
    if (*export_cmd) {
      if (*export_time_opt) ex.time_s = export_time;
      return exportCommand(log, ex);
    }
    if (*replay_cmd) return replayCommand(log, record);
    if (*check_cmd) return checkCommand(log, requirements, check_json);
    if (*report_cmd) return reportCommand(rep);
    if (*minimize_cmd) {
      if (*minimize_seed_opt) mini.seed = minimize_seed;
      if (*minimize_duration_opt) mini.duration_s = minimize_duration;
      return minimizeCommand(mini);
    }
    if (*fmea_cmd) return fmeaCommand(fmea_dir, fmea_requirements, fmea_json);
    if (*falsify_cmd) {
      if (*falsify_seed_opt) fal.seed = falsify_seed;
      return falsifyCommand(fal);
    }
    if (*margin_cmd) {
      if (*margin_seed_opt) mar.seed = margin_seed;
      if (*margin_duration_opt) mar.duration_s = margin_duration;
      return marginCommand(mar);
    }
    if (*bisect_cmd) {
      if (*bisect_seed_opt) bis.seed = bisect_seed;
      if (*bisect_duration_opt) bis.duration_s = bisect_duration;
      return bisectCommand(bis);
    }
    if (*update_cmd) return goldenUpdateCommand(gu);
    if (*materialize_cmd) return goldenMaterializeCommand(gm);
    if (*fsck_cmd) return fsckCommand(fsck_paths);
    if (*keygen_cmd) return keygenCommand(key_path, signer);
    if (*sign_cmd) return signCommand(log, key_path, sign_output);
    if (*calibrate_cmd) return calibrateCommand(cal);
    if (*plan_cmd) return campaignPlanCommand(plan_target, plan_confidence, plan_failures);
    if (*compare_cmd) return compareCampaigns(compare_a, compare_b);
    if (*campaign_cmd) {
      if (camp.dir.empty()) {
        std::cerr << "terrace campaign: --output DIR is required\n";
        return kExitBadInput;
      }
      return campaignCommand(camp);
    }
  } catch (const ScenarioError& e) {
    std::cerr << "terrace: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const mcap::Error& e) {
    std::cerr << "terrace: " << e.what() << "\n";
    return kExitBadLog;
  } catch (const std::exception& e) {
    std::cerr << "terrace: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitBadInput;
}
