#pragma once
// How a log's scenario is parsed again (replay, check, report): with the run's
// seed (its variations are drawn from it) and the timing file the run used,
// as the log recorded it (attachment timing.yaml), not as the disk holds it now.
#include "engine/scenario/scenario.hpp"
#include "logs/log_file.hpp"

namespace terrace {

inline constexpr const char* kTimingAttachment = "timing.yaml";

LoadOptions loadOptionsOf(const LogFile& log);

}  // namespace terrace
