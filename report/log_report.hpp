#pragma once
// `terrace report LOG`: one self-contained HTML page a reviewer can read
// offline — what ran (scenario, seed, build, the command that runs it again),
// its verdicts (criteria; requirements with each detection latency against its
// bound), the supervisor's states beside the fault windows, the trunk's motion
// against the command, footholds and the chosen regions over the elevation map,
// the latency budget per task, and the robot on the terrain at key moments
// (OSMesa, the URDF's link shapes).
#include <string>
#include <vector>

namespace terrace {

class LogFile;

struct LogReportOptions {
  std::string requirements;  // requirements YAML; empty: none judged
  bool images = true;        // the OSMesa views (off: no renderer needed)
  int max_images = 8;
};

struct LogReport {
  std::string html;
  std::vector<std::string> notes;  // what could not be shown, and why
  bool passed = false;             // criteria and every exercised requirement
};

// Throws ScenarioError for a bad requirements file; a log that lacks a channel
// gets a note in its section, not an exception.
LogReport logReport(const LogFile& log, const LogReportOptions& options);

}  // namespace terrace
