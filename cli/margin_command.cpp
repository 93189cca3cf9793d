// `terrace margin SCENARIO`: flags and printing; margin/ does the work.
#include <filesystem>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "cli/commands.hpp"
#include "engine/core/number_text.hpp"
#include "margin/margin.hpp"
#include "process/child_process.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;
namespace {

// With --requirement and no file: the scenario folder's requirements.yaml, or its parent's.
std::string defaultRequirements(const std::string& scenario) {
  const fs::path dir = fs::path(scenario).parent_path();
  for (const fs::path& p : {dir / "requirements.yaml", dir / ".." / "requirements.yaml"})
    if (fs::exists(p)) return p.lexically_normal().string();
  return "";
}

void probeJson(JsonWriter& j, const std::string& key, const MarginProbe& p) {
  j.key(key);
  j.begin();
  j.field("value", p.value);
  j.field("fails", p.fails);
  j.key("robustness");
  p.robustness ? j.value(*p.robustness) : j.raw("null");
  j.field("reproduce", p.reproduce);
  j.end();
}

}  // namespace

int marginCommand(const MarginCommandOptions& c) {
  catchInterrupts();  // Ctrl-C stops the trials and removes their folder before exiting
  MarginOptions o;
  o.scenario_path = c.scenario;
  o.load.seed = c.seed;
  o.duration_s = c.duration_s;
  o.fault = c.fault;
  o.field = c.field;
  o.pass_end = c.range.at(0);
  o.fail_end = c.range.at(1);
  o.tolerance = c.tolerance;
  o.criterion = c.requirement;
  o.requirements = c.requirements;
  o.jobs = c.jobs;
  o.run_timeout_s = c.run_timeout_s;
  if (!c.quiet && !c.json) o.say = [](const std::string& s) { std::cout << "margin:" << s << std::endl; };
  try {
    o.load.overrides = parseSetOptions(c.sets, {});
    if (!o.criterion.empty() && o.requirements.empty()) o.requirements = defaultRequirements(c.scenario);
    const MarginResult r = findMargin(o);
    const char* outcome = r.outcome == MarginResult::Outcome::kBoundary    ? "boundary"
                          : r.outcome == MarginResult::Outcome::kNoFailure ? "no failure in the range"
                                                                           : "fails at the passing end";
    const std::string judged = o.criterion.empty() ? "the case" : o.criterion;
    if (c.json) {
      JsonWriter j;
      j.begin();
      j.field("scenario", c.scenario);
      j.field("field", r.field_key);
      j.field("judged_by", judged);
      j.field("outcome", outcome);
      j.field("monotone", r.monotone);
      j.field("runs", static_cast<std::uint64_t>(r.runs));
      j.key("boundary");
      r.outcome == MarginResult::Outcome::kBoundary ? j.value(0.5 * (r.passes.value + r.fails.value)) : j.raw("null");
      probeJson(j, "passes", r.passes);
      probeJson(j, "fails", r.fails);
      j.end();
      std::cout << j.str() << "\n";
    } else if (r.outcome == MarginResult::Outcome::kBoundary) {
      std::cout << "margin: " << r.field_key << " (" << c.fault << "): " << judged << " passes at " << shortestText(r.passes.value)
                << " and fails at " << shortestText(r.fails.value) << " (bracket " << std::setprecision(4) << std::fabs(r.fails.value - r.passes.value)
                << " wide; " << r.runs << " runs" << (r.monotone ? "" : "; NOT monotone: a probe passed beyond a failure") << ")\n"
                << "  passes: " << r.passes.reproduce << "\n"
                << "  fails:  " << r.fails.reproduce << "\n";
    } else {
      std::cout << "margin: " << r.field_key << " (" << c.fault << "): " << outcome << " [" << shortestText(o.pass_end) << ", "
                << shortestText(o.fail_end) << "] (" << judged << "; " << r.runs << " runs)\n"
                << "  " << shortestText(r.passes.value) << (r.passes.fails ? " fails: " : " passes: ") << r.passes.reproduce << "\n"
                << "  " << shortestText(r.fails.value) << (r.fails.fails ? " fails: " : " passes: ") << r.fails.reproduce << "\n";
    }
    return r.outcome == MarginResult::Outcome::kFailsAtPassEnd ? kExitDiffers : kExitOk;
  } catch (const MarginError& e) {
    std::cerr << "terrace margin: " << e.what() << "\n";
    return e.exit_code;
  } catch (const RunError& e) {
    std::cerr << "terrace margin: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "terrace margin: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace terrace
