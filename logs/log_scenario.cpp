#include "logs/log_scenario.hpp"

namespace terrace {

LoadOptions loadOptionsOf(const LogFile& log) {
  LoadOptions load;
  const std::string seed = log.metadataValue("terrace.run", "seed");
  if (!seed.empty() && seed.size() <= 20 && seed.find_first_not_of("0123456789") == std::string::npos) {
    try {
      load.seed = std::stoull(seed);
    } catch (const std::out_of_range&) {
    }
  }
  if (const std::string* timing = log.attachment(kTimingAttachment)) load.timing_file_text = *timing;
  return load;
}

}  // namespace terrace
