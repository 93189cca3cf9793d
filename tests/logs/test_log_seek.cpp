// Divergence by seeking (logs/log_seek.hpp) against the full scan
// (compareLogs): the same tick, channel and field, found from a few chunks;
// identical logs, a longer log, a log cut short (which cannot be sought) and
// the per-channel summary.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "logs/compare.hpp"
#include "logs/log_file.hpp"
#include "logs/log_seek.hpp"

using namespace terrace;
namespace fs = std::filesystem;

namespace {

const std::string kTerrace = std::string(TERRACE_BINARY_DIR) + "/terrace";
const std::string kSource = TERRACE_SOURCE_DIR;

class LogSeek : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("terrace-seek-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const std::string run = kTerrace + " run " + kSource + "/scenarios/trot_flat.yaml --quiet --duration ";
    // b: a 60 N push from 2.345 s; c: the same run as a, 1 s longer.
    ASSERT_EQ(std::system((run + "4 --record " + path("a") + " >/dev/null").c_str()), 0);
    ASSERT_EQ(std::system((run + "4 --record " + path("b") +
                           " --fault '{type: push, start: 2.345, duration: 0.1, parameters: {force: [0, 60, 0]}}' >/dev/null")
                              .c_str()),
              0);
    ASSERT_EQ(std::system((run + "5 --record " + path("c") + " >/dev/null").c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string path(const std::string& name) { return (dir_ / (name + ".mcap")).string(); }
  static fs::path dir_;
};
fs::path LogSeek::dir_;

TEST_F(LogSeek, FindsTheSameDivergenceAsTheFullScanFromAFewChunks) {
  SeekStats stats;
  const auto seek = seekFirstDivergence(path("a"), path("b"), &stats);
  ASSERT_TRUE(seek.has_value()) << "both logs are complete and indexed: they can be sought";
  const auto a = LogFile::load(path("a")), b = LogFile::load(path("b"));
  const Divergence scan = compareLogs(*a, *b, true, Tolerances{});
  ASSERT_TRUE(scan.found);
  ASSERT_TRUE(seek->found);
  EXPECT_EQ(seek->log_time, scan.log_time);
  EXPECT_EQ(seek->channel, scan.channel);
  EXPECT_EQ(seek->field, scan.field);
  EXPECT_EQ(seek->a, scan.a);
  EXPECT_EQ(seek->b, scan.b);
  EXPECT_EQ(seek->log_time, 2'345'000'000) << "the push starts at 2.345 s";
  // 40 checkpoints (every 100 ms): a binary search compares ~log2(40) of them.
  EXPECT_LE(stats.probes, 7);
  EXPECT_LT(stats.chunks_decoded, stats.chunks_total) << stats.chunks_decoded << " of " << stats.chunks_total;
  EXPECT_EQ(stats.window_end, 2'400'000'000) << "the window of the checkpoint after the push's first tick";
}

TEST_F(LogSeek, IdenticalLogsAgreeAndALongerLogHasMoreMessages) {
  const auto same = seekFirstDivergence(path("a"), path("a"));
  ASSERT_TRUE(same.has_value());
  EXPECT_FALSE(same->found);
  const auto longer = seekFirstDivergence(path("a"), path("c"));
  ASSERT_TRUE(longer.has_value());
  ASSERT_TRUE(longer->found);
  EXPECT_EQ(longer->field, "(message)");
  EXPECT_EQ(longer->what, "the second log has more messages");
  EXPECT_GT(longer->log_time, 4'000'000'000 - 1);
}

TEST_F(LogSeek, ALogCutShortIsScannedNotSought) {
  const std::string cut = (dir_ / "cut.mcap").string();
  {
    std::ifstream in(path("b"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 2 / 3));
  }
  EXPECT_FALSE(seekFirstDivergence(path("a"), cut).has_value()) << "no footer, no index: the caller scans";
}

TEST_F(LogSeek, ThePerChannelSummaryNamesWhereEachChannelParts) {
  const auto a = LogFile::load(path("a")), b = LogFile::load(path("b"));
  Tolerances tol;
  tol.default_abs = 1e-3;
  const auto chans = channelDivergences(*a, *b, tol);
  const ChannelDivergence* gt = nullptr;
  const ChannelDivergence* faults = nullptr;
  for (const auto& c : chans) {
    if (c.topic == "/sim/ground_truth") gt = &c;
    if (c.topic == "/faults/events") faults = &c;
  }
  ASSERT_NE(gt, nullptr);
  EXPECT_EQ(gt->count_a, gt->count_b);
  EXPECT_GE(gt->first, 2'345'000'000);
  EXPECT_LE(gt->first, 2'360'000'000) << "the next ground-truth sample after the push";
  EXPECT_GT(gt->max_error, 1e-3);
  EXPECT_GE(gt->first_over, gt->first);
  EXPECT_GT(gt->over, 0u);
  ASSERT_NE(faults, nullptr);
  EXPECT_EQ(faults->count_a, 0u);
  EXPECT_EQ(faults->count_b, 2u) << "the push's start and end events";
  for (const auto& c : chans) EXPECT_GE(c.first, 2'345'000'000) << c.topic << " parted before the push";
  EXPECT_TRUE(channelDivergences(*a, *a, tol).empty());
}

}  // namespace
