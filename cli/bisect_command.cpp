// `terrace bisect --good REV --bad REV SCENARIO`: flags and printing; bisect/ does the work.
#include <iostream>

#include "bisect/bisect.hpp"
#include "cli/commands.hpp"

namespace terrace {

int bisectCommand(const BisectCommandOptions& c) {
  BisectOptions o;
  o.good = c.good, o.bad = c.bad, o.scenario = c.scenario, o.seed = c.seed, o.duration_s = c.duration_s;
  o.work_dir = c.work_dir, o.jobs = c.jobs, o.build_timeout_s = c.build_timeout_s, o.run_timeout_s = c.run_timeout_s;
  catchInterrupts();  // Ctrl-C stops the build or run and removes its worktree before exiting
  o.say = [](const std::string& s) { std::cout << "bisect: " << s << std::endl; };
  BisectResult r;
  try {
    r = bisect(o);
  } catch (const BisectError& e) {
    std::cerr << "terrace bisect: " << e.what() << "\n";
    return e.exit_code;
  }
  const auto counts = " (" + std::to_string(r.builds) + " builds, " + std::to_string(r.runs) + " runs over " +
                      std::to_string(r.commits) + " commits)";
  if (!r.found) {
    std::cout << "bisect: good and bad give the same log: no behaviour change to find" << counts << "\n";
    return kExitOk;
  }
  std::cout << "bisect: first commit whose log differs: " << r.first_bad << " \"" << r.subject << "\"" << counts << "\n";
  if (!r.ambiguous.empty()) {
    std::cout << "bisect: or one of these commits before it, which could not be tested:";
    for (const auto& c2 : r.ambiguous) std::cout << " " << c2.substr(0, 12);
    std::cout << "\n";
  }
  std::cout << "bisect: against " << r.parent.substr(0, 12) << (r.ambiguous.empty() ? " (its parent)" : " (the newest tested commit before it)")
            << ": " << formatDivergence(r.divergence, "before", "after") << "\n";
  for (const auto& p : r.probes)
    if (p.commit == r.parent || p.commit == r.first_bad) std::cout << "bisect: log of " << p.commit.substr(0, 12) << ": " << p.log << "\n";
  return kExitDiffers;  // the behaviour differs between good and bad: the commit is named above
}

}  // namespace terrace
