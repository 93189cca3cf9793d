// `terrace minimize CASE`: flags and printing; minimize/ does the work.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"
#include "minimize/minimize.hpp"
#include "process/child_process.hpp"
#include "run/run.hpp"

namespace terrace {
namespace fs = std::filesystem;

int minimizeCommand(const MinimizeCommandOptions& c) {
  catchInterrupts();  // Ctrl-C stops the trial and removes the trials' folder before exiting
  MinimizeOptions o;
  o.run_timeout_s = c.run_timeout_s;
  o.criterion = c.criterion;
  o.requirements = c.requirements;
  o.say = [&](const std::string& s) {
    if (!c.quiet) std::cout << "minimize: " << s << std::endl;
  };
  try {
    if (!c.campaign.empty()) {
      // A campaign case: its scenario, seed, variant and fault plan, as the campaign runs it.
      const Campaign camp = loadCampaign(c.campaign, c.case_name);
      const CampaignCase* k = nullptr;
      for (const CampaignCase& x : camp.cases)
        if (x.id == c.case_name) k = &x;
      if (!k) {
        std::cerr << "terrace minimize: no case '" << c.case_name << "' in " << c.campaign << "\n";
        return kExitBadInput;
      }
      o.scenario_path = k->scenario_path;
      o.load.seed = k->seed;
      o.load.overrides = k->overrides;
      o.duration_s = k->duration_s;
      if (o.requirements.empty()) o.requirements = camp.requirements;
    } else {
      o.scenario_path = c.case_name;
      o.load.seed = c.seed;
      o.load.overrides = parseSetOptions(c.sets, c.faults);
      o.duration_s = c.duration_s;
    }
    const MinimizeResult r = minimizeFaultPlan(o);
    std::cout << "minimize: " << r.runs << " runs; what keeps failing: " << r.criterion << "\n";
    if (r.fails_without_faults) {
      std::cout << "minimize: the case fails without any fault: the plan is not the cause\n";
    } else {
      std::cout << "minimize: " << r.original.size() << " fault(s) -> " << r.minimal.size() << "; the minimal plan (scenario YAML):\n";
    }
    std::cout << r.faults_yaml;
    std::cout << "reproduce: " << r.reproduce << "\n";
    if (!c.output.empty()) {
      // The whole scenario with the minimal plan; the robot path made absolute so the file works from anywhere.
      const Scenario s = loadScenario(o.scenario_path, o.load);
      YAML::Node doc = YAML::Load(s.text);
      doc["faults"] = YAML::Load("[" + [&] {
        std::string l;
        for (std::size_t i = 0; i < r.minimal.size(); ++i) l += (i ? ", " : "") + faultYaml(r.minimal[i]);
        return l;
      }() + "]");
      doc["robot"] = fs::absolute(s.robot).lexically_normal().string();
      YAML::Emitter e;
      e << doc;
      writeFileAtomically(c.output, std::string("# terrace minimize: ") + r.criterion + " still fails with this plan (" +
                                        std::to_string(r.runs) + " runs)\n" + e.c_str() + "\n");
      std::cout << "minimize: wrote " << c.output << "\n";
    }
    return kExitDiffers;  // the case fails (with its minimal plan, or without any fault)
  } catch (const MinimizeError& e) {
    std::cerr << "terrace minimize: " << e.what() << "\n";
    return e.exit_code;
  } catch (const RunError& e) {
    std::cerr << "terrace minimize: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "terrace minimize: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace terrace
