#pragma once
// `terrace report CAMPAIGN_DIR`: the campaign's evidence on one page — the
// pass-rate matrix (fault plan × scenario and variant), each requirement's
// verdict counts and detection-latency distribution against its bound, and
// the failed cases with their reproduce commands, each linked to its own log
// report where the case's log was kept.
#include <string>
#include <vector>

#include "report/log_report.hpp"

namespace terrace {

struct CampaignReportOptions {
  std::string output;        // the report's path: per-case reports go to OUTPUT_cases/ beside it
  LogReportOptions case_options;
  int max_case_reports = 50;  // failed cases reported individually (their logs rendered)
};

struct CampaignReport {
  std::string html;
  std::vector<std::pair<std::string, std::string>> case_reports;  // (path, html) to write beside it
  std::vector<std::string> notes;
  std::size_t cases = 0, passed = 0;
};

// Throws std::runtime_error naming DIR/results.jsonl and its line when a result does not parse.
CampaignReport campaignReport(const std::string& dir, const CampaignReportOptions& options);

}  // namespace terrace
