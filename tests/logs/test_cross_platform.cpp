// verify across build fingerprints: a log made under another platform key is
// compared message by message within the manifest's tolerances, and verify
// says so. The "other platform" log is made by recording with a fingerprint
// whose compiler entry differs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "engine/harness/simulation.hpp"
#include "logs/log_file.hpp"
#include "logs/recorder.hpp"

using namespace terrace;
namespace fs = std::filesystem;

namespace {

const std::string kTerrace = std::string(TERRACE_BINARY_DIR) + "/terrace";
const std::string kScenario = std::string(TERRACE_SOURCE_DIR) + "/scenarios/drop_settle.yaml";

std::pair<int, std::string> sh(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : 128, out};
}

void recordWithForeignFingerprint(const std::string& path, std::uint64_t seed) {
  Scenario s = loadScenario(kScenario);
  s.seed = seed;
  s.duration = kSecond;
  const RobotModel m = loadRobotModel(s.robot);
  Simulation sim(s, m);
  Fingerprint fp = buildFingerprint();
  for (auto& [k, v] : fp.platform)
    if (k == "compiler") v = "Clang 99.0.0";
  Recorder rec(path, RecorderOptions{}, RunInfo{s.name, s.path, s.text, s.robot, readRobotDescription(s.robot), s.seed, s.duration, 0, "run"},
               fp);
  sim.bus().setSink(&rec);
  sim.engine().setObserver(&rec);
  sim.runUntil(s.duration);
  rec.finish(s.duration);
}

}  // namespace

TEST(CrossPlatform, VerifyComparesWithinTolerancesAndSaysSo) {
  const fs::path dir = fs::temp_directory_path() / "terrace_cross_platform";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string mine = (dir / "mine.mcap").string(), foreign = (dir / "foreign.mcap").string(),
                    foreign_seed = (dir / "foreign_seed.mcap").string();
  ASSERT_EQ(sh(kTerrace + " run " + kScenario + " --duration 1 --quiet --record " + mine).first, 0);
  recordWithForeignFingerprint(foreign, loadScenario(kScenario).seed);
  recordWithForeignFingerprint(foreign_seed, 12345);

  // Same behaviour, other platform key: passes within tolerances, and says why it did not compare bits.
  auto [code, out] = sh(kTerrace + " verify " + foreign + " --golden " + mine);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("build fingerprints differ"), std::string::npos) << out;
  EXPECT_NE(out.find("compiler: 'Clang 99.0.0' != 'GNU"), std::string::npos) << out;
  EXPECT_NE(out.find("within tolerances"), std::string::npos) << out;

  // Different sensor noise is far outside the tolerances: fails, naming the field.
  std::tie(code, out) = sh(kTerrace + " verify " + foreign_seed + " --golden " + mine);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("first divergence at t="), std::string::npos) << out;
  EXPECT_NE(out.find("by more than the tolerance"), std::string::npos) << out;
  fs::remove_all(dir);
}
