// terrace campaign: many runs at once (campaign/campaign.hpp).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/fmea.hpp"
#include "campaign/statistics.hpp"
#include "cli/commands.hpp"

namespace terrace {

int campaignCommand(const CampaignCommandOptions& a) {
  CampaignOptions o;
  o.dir = a.dir;
  o.jobs = a.jobs;
  o.keep_logs = a.keep_logs;
  o.restart = a.restart;
  o.allow_mixed_builds = a.allow_mixed_builds;
  o.retry = a.retry;
  o.slurm = a.slurm;
  o.collect = a.collect;
  o.partition = a.partition;
  o.goldens = a.goldens;
  o.campaign_arg = a.goldens ? a.manifest : a.file;
  std::error_code ec;
  o.self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    std::cerr << "terrace campaign: cannot find this executable: " << ec.message() << "\n";
    return kExitInternal;
  }
  if (a.goldens == !a.file.empty()) {
    std::cerr << "terrace campaign: give a CAMPAIGN.yaml file or --goldens (one of them)\n";
    return kExitBadInput;
  }
  Campaign c;
  try {
    c = a.goldens ? goldenCampaign(a.manifest) : loadCampaign(a.file, a.run_case.empty() ? a.one_case : a.run_case);
  } catch (const std::exception& e) {
    std::cerr << "terrace campaign: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!a.run_case.empty()) return runCampaignCase(c, o, a.run_case);
  if (!a.one_case.empty()) return superviseCampaignCase(c, o, a.one_case);
  if (a.sample > 0 && a.sample < c.cases.size()) {
    sampleCases(c, a.sample, a.sample_seed);
    o.selection = " --sample " + std::to_string(a.sample) + " --sample-seed " + std::to_string(a.sample_seed);
    std::printf("campaign: a sample of %zu of the %zu cases (--sample %zu --sample-seed %llu)\n", c.cases.size(), c.all_cases, a.sample,
                static_cast<unsigned long long>(a.sample_seed));
  }
  return runCampaign(c, o);
}

int campaignPlanCommand(double target, double confidence, std::size_t failures) {
  const std::size_t n = casesNeeded(target, confidence, failures);
  if (n == 0) {
    std::cerr << "terrace campaign plan: no finite campaign shows a pass rate of " << target << " (give --target-rate in (0, 1))\n";
    return kExitBadInput;
  }
  std::printf("campaign plan: %zu cases with at most %zu failing show a pass rate of at least %g at %g confidence "
              "(one-sided exact binomial bound)\n",
              n, failures, target, confidence);
  // Beside it, what the project's usual cell sizes show.
  for (const std::size_t cases : {10u, 30u, 100u})
    std::printf("  %3zu cases, none failing: the pass rate is at least %.1f %% at %g confidence\n", cases,
                100.0 * lowerBound(cases, cases, confidence), confidence);
  return kExitOk;
}

}  // namespace terrace

namespace terrace {

int fmeaCommand(const std::string& dir, const std::string& requirements_arg, bool json) {
  namespace fs = std::filesystem;
  std::vector<ResultLine> lines;
  try {
    lines = readResultsFile((fs::path(dir) / "results.jsonl").string());
  } catch (const ResultsError& e) {
    std::cerr << "terrace fmea: " << e.what() << "\n";
    return kExitBadLog;
  }
  std::vector<JsonValue> margins;
  try {
    margins = readMarginsFile(dir);
  } catch (const ResultsError& e) {
    std::cerr << "terrace fmea: " << e.what() << "\n";
    return kExitBadLog;
  }
  if (lines.empty() && margins.empty()) {
    std::cerr << "terrace fmea: " << dir << ": no results (results.jsonl is missing or empty; run the campaign first)\n";
    return kExitBadInput;
  }
  // The requirements the campaign judged by (campaign.json), unless given.
  std::string path = requirements_arg;
  if (path.empty()) {
    std::ifstream in((fs::path(dir) / "campaign.json").string());
    std::stringstream text;
    text << in.rdbuf();
    if (const auto state = parseJson(text.str())) path = state->str("requirements");
  }
  std::vector<Requirement> reqs;
  if (!path.empty()) {
    try {
      reqs = loadRequirements(path);
    } catch (const std::exception& e) {
      std::cerr << "terrace fmea: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  std::vector<JsonValue> results;
  for (const ResultLine& l : lines) results.push_back(l.value);
  const Fmea f = buildFmea(results, reqs, margins);
  if (json) {
    std::cout << fmeaJson(f) << "\n";
  } else {
    std::cout << "fmea: " << results.size() << " cases of " << dir << (path.empty() ? " (no requirements file: none judged)" : ", judged by " + path) << "\n\n"
              << fmeaText(f);
  }
  return kExitOk;
}

}  // namespace terrace
