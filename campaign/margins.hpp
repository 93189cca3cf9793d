#pragma once
// A campaign's `margins:` section: robustness margins measured as regression
// metrics (docs/CAMPAIGNS.md). Each entry is one `terrace margin` search —
// the boundary of a fault field where its scenario starts to fail — written
// to DIR/margins.jsonl (one line per margin, kept across resumes), and
// `terrace campaign compare DIR_A DIR_B` flags a margin that moved toward its
// passing end by more than its tolerance, so a commit that halves the push the
// robot survives is caught while every pass/fail stays green.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "margin/margin.hpp"
#include "run/json.hpp"

namespace terrace {

struct CampaignMargin {
  std::string name;
  int line = 0;
  // The search (margin/margin.hpp): scenario (as the user types it, relative to the working
  // directory), fault, field, range, tolerance and criterion; jobs and requirements come from
  // the campaign run.
  MarginOptions search;
};

class YamlFields;
// `margins: {NAME: {scenario, fault, param, range: [PASS, FAIL], requirement, tol, duration, seed}}`
// (scenario relative to the campaign file); errors name file, line and key.
std::vector<CampaignMargin> parseMargins(const std::string& file, YamlFields& campaign);

// Runs every margin without a line in DIR/margins.jsonl (each with `jobs`
// probes at once; requirement ids checked against `requirements`), prints the
// table; returns false when a search could not run.
bool runMargins(const std::vector<CampaignMargin>& margins, const std::string& dir, const std::string& requirements, int jobs);

// DIR/margins.jsonl (none: empty); throws ResultsError naming PATH:LINE for a bad line.
std::vector<JsonValue> readMarginsFile(const std::string& dir);

// `terrace campaign compare DIR_A DIR_B`: pass rates per cell and margins side
// by side; 1 when anything got worse, 0 when nothing did, 3 unreadable results.
int compareCampaigns(const std::string& a, const std::string& b);

}  // namespace terrace
