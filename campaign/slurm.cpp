// Campaigns on a Slurm cluster: a job array, one task per case, each running
// `terrace campaign FILE -o DIR --case ID` (which supervises the case and
// writes DIR/cases/ID.json); --collect merges them. DIR must be on a file
// system every node sees.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "campaign/report.hpp"
#include "engine/core/exit_code.hpp"
#include "run/run.hpp"

namespace terrace {

namespace fs = std::filesystem;

std::string activeSlurmJob(const std::string& dir) {
  std::ifstream in((fs::path(dir) / "slurm" / "job_id").string());
  std::string id;
  if (!(in >> id) || id.find_first_not_of("0123456789_") != std::string::npos) return "";
  FILE* p = popen(("squeue -h -j " + id + " -o %i 2>/dev/null").c_str(), "r");
  if (!p) return "";
  char buf[256];
  bool any = false;
  while (fgets(buf, sizeof buf, p)) any = true;
  pclose(p);
  return any ? id : "";
}

int submitSlurm(const Campaign& c, const CampaignOptions& o, const std::vector<const CampaignCase*>& todo) {
  const fs::path dir = fs::absolute(o.dir);
  fs::create_directories(dir / "slurm");
  double longest = 0.0;
  for (const CampaignCase* k : todo) longest = std::max(longest, k->timeout_s);
  std::string s = "#!/bin/bash\n";
  s += "# terrace campaign " + shellQuote(c.name) + ": " + std::to_string(todo.size()) + " cases, one array task each.\n";
  s += "#SBATCH --job-name=" + shellQuote("terrace-" + c.name) + "\n";
  s += "#SBATCH --array=0-" + std::to_string(todo.size() - 1) + "\n";
  s += "#SBATCH --output=" + (dir / "slurm" / "%A_%a.out").string() + "\n";
  s += "#SBATCH --chdir=" + fs::current_path().string() + "\n";
  s += "#SBATCH --cpus-per-task=1\n";
  // The case's own timeout ends it as `timeout`; Slurm's limit is a backstop.
  s += "#SBATCH --time=" + std::to_string(static_cast<long>(std::ceil(longest / 60.0)) + 2) + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  s += "ids=(\n";
  for (const CampaignCase* k : todo) s += "  " + k->id + "\n";
  s += ")\n";
  std::string cmd = shellQuote(o.self) + " campaign ";
  cmd += o.goldens ? "--goldens --manifest " + shellQuote(fs::absolute(o.campaign_arg).string()) : shellQuote(fs::absolute(o.campaign_arg).string());
  cmd += " -o " + shellQuote(dir.string()) + " --case \"${ids[$SLURM_ARRAY_TASK_ID]}\" --keep-logs " + o.keep_logs;
  s += "exec " + cmd + "\n";
  const std::string script = (dir / "campaign.sbatch").string();
  writeFileAtomically(script, s);
  const std::string submit = "sbatch --parsable " + shellQuote(script) + " 2>&1";
  FILE* p = popen(submit.c_str(), "r");
  std::string out;
  if (p) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
  }
  const int rc = p ? pclose(p) : -1;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (rc != 0) {
    std::cerr << "terrace campaign: sbatch failed (" << (out.empty() ? "is Slurm's client installed? apt-get install slurm-client" : out)
              << "); the job script is " << script << "\n";
    return kExitInternal;
  }
  writeFileAtomically((dir / "slurm" / "job_id").string(), out + "\n");
  std::cout << "campaign: submitted " << todo.size() << " cases as Slurm job " << out << " (" << script << ")\n"
            << "campaign: collect the results with: terrace campaign " << (o.goldens ? "--goldens" : shellQuote(o.campaign_arg))
            << " -o " << shellQuote(o.dir) << o.selection << " --collect\n";
  return kExitOk;
}

}  // namespace terrace
