// `terrace falsify CAMPAIGN_FILE`: flags and printing; falsify/ does the work.
#include <iostream>

#include "cli/commands.hpp"
#include "falsify/falsify.hpp"
#include "process/child_process.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {

int falsifyCommand(const FalsifyCommandOptions& c) {
  catchInterrupts();  // Ctrl-C stops the trial and removes the trials' folder before exiting
  FalsifyOptions o;
  o.campaign_file = c.campaign;
  o.scenario = c.scenario;
  o.variant = c.variant;
  o.plan = c.plan;
  o.seed = c.seed;
  o.requirement = c.requirement;
  o.search.budget = c.budget;
  o.search.algorithm = c.algorithm;
  o.search.seed = c.search_seed;
  o.search.stop_at_failure = c.first_failure;
  o.run_timeout_s = c.run_timeout_s;
  o.minimize = !c.no_minimize;
  o.course_variations = !c.no_course_variations;
  if (!c.quiet && !c.json) o.say = [](const std::string& s) { std::cout << "falsify:" << s << std::endl; };
  try {
    const FalsifyResult r = falsify(o);
    if (c.json) {
      JsonWriter j;
      j.begin();
      j.field("cell", r.cell);
      j.field("algorithm", c.algorithm);
      j.field("search_seed", c.search_seed);
      j.field("evaluations", static_cast<std::uint64_t>(r.evaluations));
      j.key("first_failure");
      r.first_failure ? j.value(static_cast<std::uint64_t>(r.first_failure)) : j.raw("null");
      j.field("fails", r.fails);
      j.field("robustness", r.robustness);
      j.field("decided_by", r.decided_by);
      j.key("best");
      j.begin();
      for (const auto& [k, v] : r.best) j.field(k, v);
      j.end();
      j.field("reproduce", r.reproduce);
      j.field("minimal_plan", r.minimal_plan);
      j.field("minimal_reproduce", r.minimal_reproduce);
      j.end();
      std::cout << j.str() << "\n";
    } else {
      std::cout << "falsify: " << r.cell << ": " << r.dimensions.size() << " drawn field(s)";
      for (const FalsifyDimension& d : r.dimensions) std::cout << "\n  " << d.key << " ~ " << d.range;
      std::cout << "\nfalsify: " << r.evaluations << " runs (" << c.algorithm << ", search seed " << c.search_seed << "); "
                << (r.first_failure ? "first failure at run " + std::to_string(r.first_failure) : std::string("no failure found")) << "\n"
                << "falsify: the worst case" << (r.fails ? " FAILS" : " passes") << ", normalized robustness " << r.robustness
                << (r.decided_by.empty() ? "" : " (" + r.decided_by + ")") << ":\n";
      for (const auto& [k, v] : r.best) std::cout << "  " << k << " = " << v << "\n";
      std::cout << "reproduce: " << r.reproduce << "\n";
      if (!r.minimal_plan.empty()) std::cout << "falsify: minimized:\n" << r.minimal_plan << (r.minimal_reproduce.empty() ? "" : "reproduce: " + r.minimal_reproduce + "\n");
    }
    return r.fails ? kExitDiffers : kExitOk;
  } catch (const FalsifyError& e) {
    std::cerr << "terrace falsify: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::invalid_argument& e) {
    std::cerr << "terrace falsify: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const RunError& e) {
    std::cerr << "terrace falsify: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "terrace falsify: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace terrace
