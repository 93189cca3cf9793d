#pragma once
// The campaign's fault coverage, FMEA-style (`terrace fmea DIR`, and a section
// of the campaign report): one row per type of the fault table — the
// supervisor condition that detects it (the table's detected_by), the reaction
// the requirements expect, the requirements that judge it, the cases run with
// it and their pass rate with its exact 95 % interval, the worst detection
// latency against its bound, the worst robustness, the margins measured on it. A type with no detector is
// a row that says so, never left out. Diagnostic coverage: the share of types
// with a detector and a detection requirement that was exercised and never
// failed.
#include <string>
#include <vector>

#include "campaign/statistics.hpp"
#include "check/requirements.hpp"
#include "run/json.hpp"

namespace terrace {

struct FmeaRow {
  std::string type, kind;
  std::vector<std::string> detectors;     // supervisor conditions; empty: none
  std::vector<std::string> reactions;     // the states (or conditions) its requirements expect
  std::vector<std::string> requirements;  // the ids that judge it
  std::size_t cases = 0, passed = 0;
  Interval interval;                      // of the pass rate (cases > 0)
  std::size_t own_passed = 0;             // cases where every requirement judging this type held (a failure elsewhere not counted)
  Interval own_interval;
  double worst_latency = -1, latency_bound = 0;  // [s], the worst detection and its bound; -1 none
  std::vector<double> latencies;          // [s] each detected fault window's detection latency
  int undetected = 0;                     // fault windows its detection requirements judged and never saw detected
  bool has_robustness = false;
  double worst_robustness = 0;
  std::string robustness_unit, robustness_requirement;
  std::vector<std::string> margins;       // the campaign's margins on this type: "NAME: FIELD holds at X, fails at Y"
  bool covered = false;
};

struct Fmea {
  std::vector<FmeaRow> rows;  // the fault table's order
  std::size_t covered = 0;
  double coverage() const { return rows.empty() ? 0.0 : static_cast<double>(covered) / static_cast<double>(rows.size()); }
};

// From a campaign's results (each with its `faults` and `requirements`), the requirements it was
// judged by and its margins (DIR/margins.jsonl lines).
Fmea buildFmea(const std::vector<JsonValue>& results, const std::vector<Requirement>& requirements,
               const std::vector<JsonValue>& margins = {});
std::string fmeaText(const Fmea& f);
// A row's cells as the table and the report print them: "3/4 (19.4–99.4 %)" or
// "not run"; "0.02 / 0.03 / 0.04 / 0.04 s, never ×1 (0.05 s)" or "—".
std::string fmeaRateText(std::size_t passed, std::size_t cases, const Interval& ci);
std::string fmeaDetectionText(const FmeaRow& r);  // a Markdown table and the coverage line
std::string fmeaJson(const Fmea& f);

}  // namespace terrace
