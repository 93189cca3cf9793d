#pragma once
// A campaign's outputs besides results.jsonl: JUnit XML, the pass-rate table,
// and the Slurm job array that runs the cases on a cluster.
#include <ostream>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"

namespace terrace {

// DIR/junit.xml: one testcase per result line (failure: failed criteria;
// error: timeout or crash), written atomically.
void writeJunit(const Campaign& c, const std::string& dir, const std::vector<std::string>& results);
// Pass rate per scenario × variant × fault plan.
void printTable(const Campaign& c, const std::vector<std::string>& results, std::ostream& out);
bool allCasesPassed(const std::vector<std::string>& results);
// Writes DIR/campaign.sbatch (an array task per case in `todo`) and submits it.
int submitSlurm(const Campaign& c, const CampaignOptions& o, const std::vector<const CampaignCase*>& todo);
// The job id in DIR/slurm/job_id while squeue still lists it, else "".
std::string activeSlurmJob(const std::string& dir);

}  // namespace terrace
