// terrace calibrate LOG... -o timing.yaml [--scale K] [--task NAME]...
#include <cmath>
#include <iostream>

#include "calibrate/calibrate.hpp"
#include "cli/commands.hpp"
#include "engine/core/number_text.hpp"
#include "run/run.hpp"

namespace terrace {

int calibrateCommand(const CalibrateOptions& o) {
  try {
    const Calibration c = calibrate(o.logs, o.tasks.empty() ? kCalibratedTasks : o.tasks, o.scale);
    writeFileAtomically(o.output, c.yaml());
    std::cout << "calibrate: " << o.output << " from " << c.sources.size() << " log" << (c.sources.size() == 1 ? "" : "s")
              << (o.scale != 1.0 ? ", scaled " + shortestText(o.scale) : "") << "\n";
    const auto ms = [](double v) { return shortestText(std::round(v * 1e3) / 1e3); };
    for (const TaskCalibration& t : c.tasks)
      std::cout << "  " << t.task << ": " << t.samples << " releases, median " << ms(t.at(0.5)) << " ms, p99 " << ms(t.at(0.99))
                << " ms, max " << ms(t.at(1.0)) << " ms\n";
    return kExitOk;
  } catch (const CalibrateError& e) {
    std::cerr << "terrace calibrate: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "terrace calibrate: cannot write " << o.output << ": " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace terrace
