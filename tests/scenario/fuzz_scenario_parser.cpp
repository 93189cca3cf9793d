// libFuzzer target: any bytes given as a scenario file either parse or raise
// ScenarioError (which the CLI turns into exit 2); nothing else may escape,
// and nothing may crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const terrace::Scenario s = terrace::parseScenario("fuzz.yaml", std::string(reinterpret_cast<const char*>(data), size));
    volatile std::size_t keep = s.terrain.features.size() + s.commands.size() + s.faults.size();
    (void)keep;
  } catch (const terrace::ScenarioError&) {
  }
  return 0;
}
