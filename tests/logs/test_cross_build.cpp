// verify across build fingerprints.
//  - Same numbers under another fingerprint: the hashes are identical, and
//    verify says that is why it passes.
//  - A genuinely different build (terrace_x87: the MPC model's arithmetic in
//    x87 80-bit registers, cli/CMakeLists.txt; gcc builds only) whose log hash
//    differs from the golden's:
//    the closed-loop comparison within tolerances fails (the loop amplifies the
//    last bit), the replay-based mode passes with every output within its
//    tolerance, and names the mode and why.
//  - Replay mode still fails what it should: another case (seed, scenario).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/harness/simulation.hpp"
#include "logs/log_file.hpp"
#include "logs/recorder.hpp"

using namespace terrace;
namespace fs = std::filesystem;

namespace {

const std::string kTerrace = std::string(TERRACE_BINARY_DIR) + "/terrace";
const std::string kVariant = std::string(TERRACE_BINARY_DIR) + "/terrace_x87";
const std::string kSource = TERRACE_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/drop_settle.yaml";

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
  fp.setPlatform("compiler", "Clang 99.0.0");
  Recorder rec(path, RecorderOptions{}, RunInfo{s.name, s.path, s.text, s.robot, readRobotDescription(s.robot), s.seed, s.duration, 0, "run"},
               fp);
  sim.bus().setSink(&rec);
  sim.engine().setObserver(&rec);
  sim.runUntil(s.duration);
  rec.finish(s.duration, {{"fell", sim.monitor().fell ? "true" : "false"}});
}

std::string hashOf(const std::string& log) { return LogFile::load(log)->hash(); }

class CrossBuild : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terrace_cross_build_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(CrossBuild, IdenticalHashesPassAcrossFingerprintsAndVerifySaysWhy) {
  const std::string mine = tmp("mine.mcap"), foreign = tmp("foreign.mcap");
  ASSERT_EQ(sh(kTerrace + " run " + kScenario + " --duration 1 --quiet --record " + mine).first, 0);
  recordWithForeignFingerprint(foreign, loadScenario(kScenario).seed);
  auto [code, out] = sh(kTerrace + " verify " + foreign + " --golden " + mine);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("build fingerprints differ"), std::string::npos) << out;
  EXPECT_NE(out.find("compiler: 'Clang 99.0.0' != '"), std::string::npos) << out;
  EXPECT_NE(out.find("hashes are identical"), std::string::npos) << out;
}

TEST_F(CrossBuild, ReplayModeRejectsAnotherCase) {
  const std::string mine = tmp("mine.mcap"), foreign_seed = tmp("foreign_seed.mcap");
  ASSERT_EQ(sh(kTerrace + " run " + kScenario + " --duration 1 --quiet --record " + mine).first, 0);
  recordWithForeignFingerprint(foreign_seed, 12345);
  auto [code, out] = sh(kTerrace + " verify " + foreign_seed + " --golden " + mine);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("replay mode"), std::string::npos) << out;
  EXPECT_NE(out.find("not the same case: seed '12345'"), std::string::npos) << out;
  // Closed-loop logs of different noise are far outside the tolerances too.
  std::tie(code, out) = sh(kTerrace + " verify " + foreign_seed + " --golden " + mine + " --mode tolerance");
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("by more than the tolerance"), std::string::npos) << out;
}

TEST_F(CrossBuild, AGenuinelyDifferentBuildPassesByReplayWhereTheClosedLoopComparisonFails) {
#ifndef TERRACE_HAVE_X87_VARIANT
  GTEST_SKIP() << "terrace_x87 is built by gcc only (the gcc build of make test runs this)";
#endif
  // The golden keeps its inputs as digests only: materialized (re-recorded by this build, checked
  // against the golden's hash), it is the golden's full log bit for bit, inputs and all.
  const std::string golden = tmp("trot_flat.mcap"), log = tmp("x87.mcap"), manifest = " --manifest " + kSource + "/golden/MANIFEST.yaml";
  const auto [mcode, mout] = sh("cd " + kSource + " && " + kTerrace + " golden materialize trot_flat -o " + golden);
  ASSERT_EQ(mcode, 0) << mout;
  ASSERT_EQ(LogFile::load(golden)->hash(), LogFile::load(kSource + "/golden/trot_flat.mcap")->hash());
  const auto g = LogFile::load(golden);
  const double duration = toSeconds(std::stoll(g->metadataValue("terrace.run", "duration_ns")));
  ASSERT_EQ(sh(kVariant + " run " + kSource + "/scenarios/trot_flat.yaml --quiet --duration " + std::to_string(duration) +
               " --record " + log).first, 0);
  // Genuinely different numbers: the log hash is not the golden's (this build's is, tests/golden).
  ASSERT_NE(hashOf(log), g->hash());

  auto [code, out] = sh(kVariant + " verify " + log + " --golden " + golden + manifest + " --mode tolerance");
  EXPECT_EQ(code, 1) << "the closed loop should have amplified the x87 rounding past the tolerances:\n" << out;
  EXPECT_NE(out.find("first divergence at t="), std::string::npos) << out;

  std::tie(code, out) = sh(kVariant + " verify " + log + " --golden " + golden + manifest);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("build_variant: 'engine/mpc/kinodynamic_model.cpp with -mfpmath=387"), std::string::npos) << out;
  EXPECT_NE(out.find("replay mode — the hashes differ"), std::string::npos) << out;
  EXPECT_NE(out.find("all within tolerances"), std::string::npos) << out;
  EXPECT_NE(out.find("closed loop meets its criteria"), std::string::npos) << out;
  // The replay really compared different numbers: some MPC statuses (float64 costs and residuals; the
  // policy's float32 nodes can round the x87 differences away) were not bit-identical.
  const std::string report = out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex(R"(/mpc/status +max \|d\| (\S+) .*; (\d+) not bit-identical)"))) << report;
  EXPECT_GT(std::stod(m[1]), 0.0) << out;
  EXPECT_GT(std::stoi(m[2]), 0) << out;
}

TEST_F(CrossBuild, ReplayModeRejectsAChangedScenario) {
  // A gain changed in the scenario: another case, whatever the replay would say.
  const std::string scen = tmp("stand.yaml"), log = tmp("stand.mcap");
  std::ifstream in(kSource + "/scenarios/stand.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(ss.str(), std::regex("kp: 300\n"), "kp: 300.000000000001\n");
  ASSERT_NE(text, ss.str());
  text = std::regex_replace(text, std::regex("robots/quadruped.urdf"), kSource + "/scenarios/robots/quadruped.urdf");
  std::ofstream(scen) << text;
  ASSERT_EQ(sh(kTerrace + " run " + scen + " --quiet --record " + log).first, 0);
  auto [code, out] = sh(kTerrace + " verify " + log + " --golden " + kSource + "/golden/stand.mcap --mode replay");
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("not the same case"), std::string::npos) << out;
}
