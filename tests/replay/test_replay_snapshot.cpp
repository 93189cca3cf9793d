// Replay and snapshots through the command line, checked with the log reader:
// open-loop replay reproduces every stack output, a resumed run continues
// bit-exactly, and a 1e-12 gain change is caught at its first tick.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "logs/log_file.hpp"

using namespace terrace;
namespace fs = std::filesystem;

namespace {

const std::string kTerrace = std::string(TERRACE_BINARY_DIR) + "/terrace";
const std::string kSource = TERRACE_SOURCE_DIR;

struct Result {
  int code;
  std::string out;
};

Result sh(const std::string& cmd) {
  Result r{0, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

std::vector<const LogMessage*> tail(const LogFile& log, Time from) {
  std::vector<const LogMessage*> out;
  for (const auto& m : log.messages())
    if (m.log_time >= from) out.push_back(&m);
  return out;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("terrace_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }

  // Runs `scenario_args`, replays the log open loop and verifies the replay's log against it.
  void expectReplayReproduces(const std::string& scenario_args) {
    const std::string log = tmp("run.mcap"), again = tmp("replayed.mcap");
    ASSERT_EQ(sh(kTerrace + " run " + kSource + "/scenarios/" + scenario_args + " --quiet --record " + log).code, 0);
    const Result r = sh(kTerrace + " replay " + log + " --record " + again);
    ASSERT_EQ(r.code, 0) << r.out;
    const Result v = sh(kTerrace + " verify " + again + " --golden " + log);
    EXPECT_EQ(v.code, 0) << v.out;
  }

  // A run snapshotted at `at_s` and resumed ends with the uninterrupted run's hash
  // and the same messages from the snapshot time on.
  void expectResumeIsBitExact(const std::string& scenario_args, const std::string& at_s) {
    const std::string full = tmp("full.mcap"), snap = tmp("state.snap"), resumed = tmp("resumed.mcap");
    const std::string scenario = kSource + "/scenarios/" + scenario_args;
    ASSERT_EQ(sh(kTerrace + " run " + scenario + " --quiet --record " + full).code, 0);
    ASSERT_EQ(sh(kTerrace + " run " + scenario + " --quiet --snapshot-at " + at_s + " --snapshot " + snap).code, 0);
    ASSERT_EQ(sh(kTerrace + " run --resume " + snap + " --quiet --record " + resumed).code, 0);
    const auto a = LogFile::load(full);
    const auto b = LogFile::load(resumed);
    ASSERT_TRUE(a->complete() && b->complete());
    EXPECT_EQ(a->hash(), b->hash());
    EXPECT_EQ(tail(*a, static_cast<Time>(std::llround(std::stod(at_s) * 1e9))).size(), b->messages().size());
  }

  fs::path dir_;
};

}  // namespace

TEST_F(Cli, ReplayReproducesEveryOutputAndTheLog) {
  const std::string log = tmp("run.mcap"), again = tmp("replayed.mcap");
  ASSERT_EQ(sh(kTerrace + " run " + kSource + "/scenarios/drop_settle.yaml --duration 1.5 --quiet --record " + log).code, 0);
  const Result r = sh(kTerrace + " replay " + log + " --record " + again);
  ASSERT_EQ(r.code, 0) << r.out;
  // 400 Hz x 1.5 s: a joint command each, and the safety layer's events where the landing saturates the drives.
  EXPECT_NE(r.out.find("614 stack outputs from 600 task runs"), std::string::npos) << r.out;
  const Result v = sh(kTerrace + " verify " + again + " --golden " + log);
  EXPECT_EQ(v.code, 0) << v.out;
}

TEST_F(Cli, ReplayReproducesTheMpcStack) {
  // Estimator, SQP and whole-body QP, open loop from the recorded sensors and timing.
  expectReplayReproduces("trot_in_place.yaml --duration 1");
}

TEST_F(Cli, ResumedMpcRunContinuesBitExactly) { expectResumeIsBitExact("trot_in_place.yaml --duration 1.5", "0.7013"); }

TEST_F(Cli, ReplayReproducesThePerceptionStack) {
  // Estimator, perception (map, steppability, planes, SDF) and the MPC, open loop
  // from the recorded depth images, sensors and timing.
  expectReplayReproduces("perceive_step.yaml --duration 0.8");
}

TEST_F(Cli, ResumedPerceptionRunContinuesBitExactly) {
  // The snapshot carries the elevation map, the cameras' noise streams and the
  // perception task's bookkeeping.
  expectResumeIsBitExact("perceive_step.yaml --duration 1.2", "0.6013");
}

TEST_F(Cli, ReplayReproducesAFaultedMpcRun) {
  // The faults are in what was recorded: the sensors' messages as the stack got
  // them, the task events with the MPC's late and skipped releases.
  expectReplayReproduces(
      "trot_in_place.yaml --duration 1 --fault '{type: mpc_overrun, start: 0.3, duration: 0.2, parameters: {latency_ms: 25}}' "
      "--fault '{type: imu_bias, start: 0.2, duration: 0.5, parameters: {bias: [0.02, 0, 0]}}' --fault '{type: mpc_skip, start: 0.6, duration: 0.05}' "
      "--fault '{type: encoder_noise, start: 0.1, duration: 0.5}' --fault '{type: cpu_load, target: all, start: 0.7, duration: 0.1, parameters: {factor: 1.5}}'");
}

TEST_F(Cli, ResumedRunInsideCameraFaultsContinuesBitExactly) {
  // The snapshot carries each fault's random stream and the frame a stale-image fault repeats.
  expectResumeIsBitExact(
      "perceive_step.yaml --duration 1.0 --fault '{type: stale_image, target: front, start: 0.4, duration: 0.5}' "
      "--fault '{type: sunlight_holes, target: rear, start: 0.3, duration: 0.6}' --fault '{type: sensor_delay, target: encoders, start: 0.5, duration: 0.3}'",
      "0.6013");
}

TEST_F(Cli, PerceptionSummaryAndLayerExport) {
  const std::string log = tmp("perceive.mcap"), csv = tmp("elevation.csv"), png = tmp("sdf.png");
  const std::string summary = tmp("summary.json");
  ASSERT_EQ(sh(kTerrace + " run " + kSource + "/scenarios/perceive_step.yaml --duration 0.5 --quiet --record " + log +
               " --summary-json " + summary)
                .code,
            0);
  std::ifstream js(summary);
  const std::string json((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"perception\":{\"stamp_s\":0.45"), std::string::npos) << json;  // the run summary's newest update
  EXPECT_NE(json.find("\"any_free\":true"), std::string::npos) << json;
  const std::string map = " --channel /perception/map --layer ";
  Result r = sh(kTerrace + " export " + log + map + "elevation --format csv --time 0.3 -o " + csv);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  // The grid of update 4, released at 208 ms (phase 8 ms), visible 15-23 ms later (the modelled latency).
  const std::string prefix = "# layer=elevation channel=/perception/map log_time_ns=";
  ASSERT_EQ(line.rfind(prefix, 0), 0u) << line;
  const long long visible = std::stoll(line.substr(prefix.size()));
  EXPECT_GE(visible, 223000000) << line;
  EXPECT_LE(visible, 231000000) << line;
  EXPECT_NE(line.find(" rows=100 cols=100 cell_x=0.04"), std::string::npos) << line;
  int rows = 0, finite = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream cells(line);
    std::string v;
    int cols = 0;
    while (std::getline(cells, v, ',')) ++cols, finite += v != "nan";
    EXPECT_EQ(cols, 100);
  }
  EXPECT_EQ(rows, 100);
  EXPECT_GT(finite, 1000);
  r = sh(kTerrace + " export " + log + map + "sdf --format png -o " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream p(png, std::ios::binary);
  std::string head(24, '\0');
  p.read(head.data(), 24);
  EXPECT_EQ(head.substr(1, 3), "PNG");
  const auto be32 = [&](int at) {
    return (static_cast<unsigned char>(head[at]) << 24) | (static_cast<unsigned char>(head[at + 1]) << 16) |
           (static_cast<unsigned char>(head[at + 2]) << 8) | static_cast<unsigned char>(head[at + 3]);
  };
  EXPECT_EQ(be32(16), 400);  // IHDR width: 4 pixels a cell
  EXPECT_EQ(be32(20), 400);
  // Bad requests name what is wrong and exit 2.
  r = sh(kTerrace + " export " + log + map + "bogus --format csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("has no layer 'bogus'; it has: elevation variance"), std::string::npos) << r.out;
  r = sh(kTerrace + " export " + log + " --channel /sensors/imu --layer elevation --format csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("needs a foxglove.Grid channel"), std::string::npos) << r.out;
  EXPECT_EQ(sh(kTerrace + " export " + log + map + "sdf --format png").code, 2);  // png needs -o
  EXPECT_EQ(sh(kTerrace + " export " + log + " --channel /sensors/imu --format png").code, 2);
}

TEST_F(Cli, InfeasibleCommandIsReportedNotACrash) {
  // 5 m/s is beyond this robot: the run completes, the SQP's non-convergence is
  // logged and counted, and the log still replays bit for bit.
  std::ifstream in(kSource + "/scenarios/trot_flat.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(ss.str(), std::regex("vx: 0.5"), "vx: 5.0");
  text = std::regex_replace(text, std::regex("robots/quadruped.urdf"), kSource + "/scenarios/robots/quadruped.urdf");
  const std::string scen = tmp("fast.yaml"), log = tmp("fast.mcap"), summary = tmp("fast.json");
  std::ofstream(scen) << text;
  const Result r = sh(kTerrace + " run " + scen + " --duration 3 --quiet --record " + log + " --summary-json " + summary);
  ASSERT_EQ(r.code, 1) << r.out;  // it completes, and fails its tracking criteria (exit 1, not a crash)
  std::ifstream js(summary);
  std::stringstream j;
  j << js.rdbuf();
  const std::string json = j.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, std::regex("\"mpc_nonconverged_count\":([0-9]+)"))) << json;
  EXPECT_GT(std::stoi(m[1]), 10);
  EXPECT_EQ(sh(kTerrace + " replay " + log).code, 0);
}

TEST_F(Cli, ReplayDetectsAChangedController) {
  // Same inputs, a stack with a different gain: the first output differs.
  const std::string log = tmp("run.mcap"), scen = tmp("drop.yaml"), changed = tmp("changed.mcap");
  ASSERT_EQ(sh(kTerrace + " run " + kSource + "/scenarios/drop_settle.yaml --duration 0.5 --quiet --record " + log).code, 0);
  // Rewrite the log's stored scenario by recording a run of a changed copy,
  // then replay the original inputs through it: verify must fail on joint_command.
  std::ifstream in(kSource + "/scenarios/drop_settle.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(ss.str(), std::regex("kp: 300"), "kp: 301");
  text = std::regex_replace(text, std::regex("robots/quadruped.urdf"), kSource + "/scenarios/robots/quadruped.urdf");
  std::ofstream(scen) << text;
  ASSERT_EQ(sh(kTerrace + " run " + scen + " --duration 0.5 --quiet --record " + changed).code, 0);
  const Result v = sh(kTerrace + " verify " + changed + " --golden " + log);
  EXPECT_EQ(v.code, 1) << v.out;
  EXPECT_NE(v.out.find("/control/joint_command"), std::string::npos) << v.out;
}

TEST_F(Cli, ResumedRunContinuesBitExactly) {
  const std::string full = tmp("full.mcap"), first = tmp("first.mcap"), snap = tmp("state.snap"), resumed = tmp("resumed.mcap");
  const std::string scenario = kSource + "/scenarios/drop_settle.yaml --duration 2";
  ASSERT_EQ(sh(kTerrace + " run " + scenario + " --quiet --record " + full).code, 0);
  // Not on a task boundary: mid-way between physics steps, with a drive command in flight.
  const Result s = sh(kTerrace + " run " + scenario + " --quiet --record " + first + " --snapshot-at 1.0003 --snapshot " + snap);
  ASSERT_EQ(s.code, 0) << s.out;
  const Result r = sh(kTerrace + " run --resume " + snap + " --quiet --record " + resumed);
  ASSERT_EQ(r.code, 0) << r.out;

  const auto a = LogFile::load(full);
  const auto b = LogFile::load(resumed);
  ASSERT_TRUE(a->complete() && b->complete());
  const Time T = 1000300000;
  const auto ta = tail(*a, T), tb = tail(*b, T);
  ASSERT_GT(ta.size(), 1000u);
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) {
    ASSERT_EQ(a->channel(ta[i]->channel)->topic, b->channel(tb[i]->channel)->topic) << "message " << i;
    ASSERT_EQ(ta[i]->log_time, tb[i]->log_time) << "message " << i;
    ASSERT_EQ(ta[i]->sequence, tb[i]->sequence) << "message " << i;
    ASSERT_EQ(ta[i]->data, tb[i]->data) << "message " << i << " on " << a->channel(ta[i]->channel)->topic << " at " << ta[i]->log_time;
  }
  EXPECT_EQ(a->hash(), b->hash());
}

TEST_F(Cli, SnapshotOfAnotherFormatIsRejected) {
  const std::string snap = tmp("bad.snap");
  std::ofstream(snap) << "not a snapshot";
  const Result r = sh(kTerrace + " run --resume " + snap);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(snap), std::string::npos) << r.out;
}

TEST_F(Cli, TinyGainChangeFailsVerifyAtTheFirstTick) {
  const std::string scen = tmp("stand.yaml"), log = tmp("perturbed.mcap");
  std::ifstream in(kSource + "/scenarios/stand.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(ss.str(), std::regex("kp: 300\n"), "kp: 300.000000000001\n");  // +1e-12
  ASSERT_NE(text, ss.str());
  text = std::regex_replace(text, std::regex("robots/quadruped.urdf"), kSource + "/scenarios/robots/quadruped.urdf");
  std::ofstream(scen) << text;
  ASSERT_EQ(sh(kTerrace + " run " + scen + " --duration 1 --quiet --record " + log).code, 0);
  // Bit for bit in the gcc and the clang build alike (their goldens' hashes are identical). The golden
  // keeps the joint commands as checkpoint digests: it names the channel and the first window.
  Result v = sh(kTerrace + " verify " + log + " --golden " + kSource + "/golden/stand.mcap --mode exact");
  EXPECT_EQ(v.code, 1) << v.out;
  EXPECT_NE(v.out.find("first divergence at t=0 ns (0 s), channel /control/joint_command, field (window digest)"), std::string::npos)
      << v.out;
  // Its materialized full log (re-recorded and checked by the golden's hash) names the tick and the field.
  const std::string full = tmp("stand_full.mcap");
  const Result m = sh("cd " + kSource + " && " + kTerrace + " golden materialize stand -o " + full);
  ASSERT_EQ(m.code, 0) << m.out;
  v = sh(kTerrace + " verify " + log + " --golden " + full + " --manifest " + kSource + "/golden/MANIFEST.yaml --mode exact");
  EXPECT_EQ(v.code, 1) << v.out;
  // The controller's first command becomes visible 1-2 ms after its release at 0 (its modelled latency).
  const std::string at = "first divergence at t=";
  ASSERT_NE(v.out.find(at), std::string::npos) << v.out;
  const long long t = std::stoll(v.out.substr(v.out.find(at) + at.size()));
  EXPECT_GE(t, 1000000) << v.out;
  EXPECT_LE(t, 2000000) << v.out;
  EXPECT_NE(v.out.find("channel /control/joint_command, field kp[0]"), std::string::npos) << v.out;
}

// A thinned log (thinned goldens): the heavy channels hashed but kept as window
// digests. It verifies a full run bit for bit, names a digest-only channel and
// its window when only that channel differs, refuses replay and export of what
// it does not hold, and a snapshot carries a half-open window's digests.
TEST_F(Cli, ThinnedLogComparesBitForBitByWindowDigests) {
  const std::string full = tmp("full.mcap"), thin = tmp("thin.mcap"), noisier = tmp("noisier.mcap");
  const std::string scenario = kSource + "/scenarios/perceive_step.yaml --duration 1 --quiet";
  const std::string digest_only = " --digest-only '/sensors/depth/*' --digest-only '/perception/*'";
  ASSERT_EQ(sh(kTerrace + " run " + scenario + " --record " + full).code, 0);
  ASSERT_EQ(sh(kTerrace + " run " + scenario + " --record " + thin + digest_only).code, 0);
  const auto a = LogFile::load(full);
  const auto b = LogFile::load(thin);
  ASSERT_TRUE(a->complete() && b->complete());
  EXPECT_EQ(a->hash(), b->hash());
  EXPECT_LT(fs::file_size(thin) * 3, fs::file_size(full));
  ASSERT_EQ(b->digestOnlyTopics().size(), 5u);  // two cameras, map, planes, snapshot
  EXPECT_EQ(b->digestedCount("/sensors/depth/front"), a->channelByTopic("/sensors/depth/front")->count);
  EXPECT_EQ(b->channelByTopic("/sensors/depth/front")->count, 0u);

  Result v = sh(kTerrace + " verify " + full + " --golden " + thin + " --mode exact");
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_NE(v.out.find("bit for bit"), std::string::npos) << v.out;

  // A 5e-5 relative change of one camera's noise: only its images differ.
  ASSERT_EQ(sh(kTerrace + " run " + scenario + " --record " + noisier + " --set 'perception.cameras[0].noise_stddev_per_m2=0.0020001'").code, 0);
  v = sh(kTerrace + " verify " + noisier + " --golden " + thin + " --mode exact");
  EXPECT_EQ(v.code, 1) << v.out;
  EXPECT_NE(v.out.find("first divergence at t=0 ns (0 s), channel /sensors/depth/front, field (window digest)"), std::string::npos) << v.out;
  // Against the full log the same image is found by its bytes, summarized (not 50 kB of escapes).
  v = sh(kTerrace + " verify " + noisier + " --golden " + full + " --mode exact");
  EXPECT_EQ(v.code, 1) << v.out;
  EXPECT_TRUE(std::regex_search(v.out, std::regex("channel /sensors/depth/front, field data: log=50880 bytes, byte [0-9]+ = 0x"))) << v.out;
  EXPECT_LT(v.out.size(), 1000u);

  const Result rp = sh(kTerrace + " replay " + thin);
  EXPECT_EQ(rp.code, 2) << rp.out;
  EXPECT_NE(rp.out.find("thinned"), std::string::npos) << rp.out;
  const Result ex = sh(kTerrace + " export " + thin + " --channel /sensors/depth/rear --format jsonl");
  EXPECT_EQ(ex.code, 2) << ex.out;
  EXPECT_NE(ex.out.find("window digests only"), std::string::npos) << ex.out;

  // Snapshot 0.3 ms after the 0.5 s images: the resumed thinned log's first
  // window (ending 0.6 s) still digests them, as the full log's does.
  const std::string snap = tmp("state.snap"), first = tmp("first.mcap"), resumed = tmp("resumed.mcap");
  ASSERT_EQ(sh(kTerrace + " run " + scenario + " --record " + first + digest_only + " --snapshot-at 0.5003 --snapshot " + snap).code, 0);
  const Result r = sh(kTerrace + " run --resume " + snap + " --quiet --record " + resumed + digest_only);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto c = LogFile::load(resumed);
  ASSERT_TRUE(c->complete());
  EXPECT_EQ(c->hash(), a->hash());
  ASSERT_FALSE(c->checkpoints().empty());
  ASSERT_EQ(c->checkpoints()[0].end, 600 * kMillisecond);
  std::size_t k = 0;
  while (k < a->checkpoints().size() && a->checkpoints()[k].end != 600 * kMillisecond) ++k;
  ASSERT_LT(k, a->checkpoints().size());
  const auto want = a->windowDigests(k, c->digestOnlyTopics()), got = c->windowDigests(0, c->digestOnlyTopics());
  ASSERT_TRUE(want.count("/sensors/depth/front"));
  EXPECT_EQ(want.at("/sensors/depth/front").count, 2u);  // the images at 0.5 and 0.55 s
  EXPECT_TRUE(want == got);
}
