// depth_degraded: a depth image's quality from its pixels (noise, blur,
// sunlight's holes) against the camera's noise model — on synthetic images
// with a known answer, then in closed loop: each depth fault detected within
// REQ-DEPTH-NOISE/-SUNLIGHT-HOLES/-MOTION-BLUR's 0.5 s on flat ground and on
// the 10 cm stairs, and never raised in the same runs without the fault.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/supervisor/image_quality.hpp"
#include "tests/supervisor/closed_loop.hpp"

using namespace terrace;
using namespace terrace::testing;

namespace {

constexpr int kW = 160, kH = 100;
constexpr double kSigma = 0.002;  // the courses' cameras: σ = 0.002 z²

// A wall at depth z (+ a gentle slope along the rows) in millimetres, with
// white noise of σ z²; `blur` px: each pixel the mean along its row; holes:
// pixels set dark in round patches.
foxglove::RawImage wall(double z0, double sigma, int blur, int patches, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> z(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double d = z0 + 0.004 * y;
      z[y * kW + x] = d + sigma * d * d * noise(rng);
    }
  if (blur > 1) {
    std::vector<double> b(z.size());
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        double sum = 0;
        int n = 0;
        for (int k = -blur / 2; k <= blur / 2; ++k)
          if (x + k >= 0 && x + k < kW) sum += z[y * kW + x + k], ++n;
        b[y * kW + x] = sum / n;
      }
    z = b;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int p = 0; p < patches; ++p) {
    const double cx = u(rng) * kW;
    const double cy = u(rng) * kH;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= 64.0) z[y * kW + x] = 0.0;
  }
  foxglove::RawImage img;
  img.set_width(kW), img.set_height(kH), img.set_encoding("16UC1"), img.set_step(2 * kW);
  std::string data(2 * z.size(), '\0');
  for (std::size_t i = 0; i < z.size(); ++i) {
    const auto mm = static_cast<std::uint16_t>(std::lround(z[i] * 1000.0));
    data[2 * i] = static_cast<char>(mm & 0xff), data[2 * i + 1] = static_cast<char>(mm >> 8);
  }
  img.set_data(data);
  return img;
}

// Every depth_degraded report of a run: none before `onset`, the first within `bound` after it.
void expectDepthDegraded(Scenario sc, Time onset, Time until, const std::string& what) {
  Closed r(std::move(sc), until);
  expectDetected(r.states, "depth_degraded", onset, 500 * kMillisecond, what);
  EXPECT_FALSE(r.sim->monitor().fell) << what << ": " << r.sim->monitor().fell_reason;
}

void expectNoDepthAlarm(Scenario sc, Time until, const std::string& what) {
  Closed r(std::move(sc), until);
  ASSERT_FALSE(r.states.trace.empty());
  EXPECT_FALSE(r.states.firstWith("depth_degraded")) << what << ": a false alarm at " << r.states.firstWith("depth_degraded")->stamp_ns();
}

Scenario faultFile(const std::string& name, bool without_fault) {
  Scenario sc = loadScenario(std::string(TERRACE_SOURCE_DIR) + "/scenarios/faults/" + name + ".yaml");
  if (without_fault) sc.faults.clear();
  return sc;
}

}  // namespace

TEST(DepthQuality, RoughnessIsThreeSigmaForTheCamerasOwnNoise) {
  std::vector<std::uint8_t> valid;
  const ImageQuality q = judgeDepthImage(wall(1.5, kSigma, 1, 0, 1), valid);
  EXPECT_NEAR(q.roughness / kSigma, kRoughnessPerSigma, 0.3);
  EXPECT_EQ(q.new_holes, 0.0);  // no previous image
  EXPECT_EQ(valid.size(), static_cast<std::size_t>(kW * kH));
}

TEST(DepthQuality, NoiseRaisesBlurLowersTheRoughness) {
  std::vector<std::uint8_t> valid;
  const double nominal = judgeDepthImage(wall(1.5, kSigma, 1, 0, 2), valid).roughness;
  const double noisy = judgeDepthImage(wall(1.5, 5 * kSigma, 1, 0, 3), valid).roughness;
  const double blurred = judgeDepthImage(wall(1.5, kSigma, 7, 0, 4), valid).roughness;
  EXPECT_GT(noisy, 3.0 * nominal);  // depth_noisy_factor
  EXPECT_LT(blurred, 0.65 * nominal);  // depth_smooth_factor
}

TEST(DepthQuality, NewHolesAreThePixelsThatWentDarkSinceThePreviousImage) {
  std::vector<std::uint8_t> valid;
  judgeDepthImage(wall(1.5, kSigma, 1, 0, 5), valid);
  const ImageQuality q = judgeDepthImage(wall(1.5, kSigma, 1, 20, 6), valid);
  EXPECT_GT(q.new_holes, 0.12);  // 20 patches of 8 px on 160 x 100: ~20 % less their overlaps
  EXPECT_LT(q.new_holes, 0.25);
  // The same dark pixels again are not new.
  EXPECT_LT(judgeDepthImage(wall(1.5, kSigma, 1, 20, 6), valid).new_holes, 1e-9);
  // Not a 16UC1 image: nothing judged, nothing remembered.
  foxglove::RawImage other = wall(1.5, kSigma, 1, 0, 7);
  other.set_encoding("32FC1");
  const ImageQuality none = judgeDepthImage(other, valid);
  EXPECT_EQ(none.roughness, 0.0);
  EXPECT_TRUE(valid.empty());
}

TEST(DepthQuality, EachDepthFaultIsReportedOnFlatGroundAndNeverWithoutIt) {
  for (const char* name : {"depth_noise", "sunlight_holes", "motion_blur"}) {
    expectDepthDegraded(faultFile(name, false), 1500 * kMillisecond, 3 * kSecond, std::string("scenarios/faults/") + name + ".yaml");
    expectNoDepthAlarm(faultFile(name, true), 3 * kSecond, std::string("scenarios/faults/") + name + ".yaml without its fault");
  }
}

TEST(DepthQuality, EachDepthFaultIsReportedOnTheStairs) {
  // stairs_10, seed 101: climbing the first steps at 4 s.
  expectNoDepthAlarm(courseWithFaults("stairs_10", "[]"), 5500 * kMillisecond, "stairs_10");
  for (const char* fault : {"{type: depth_noise, target: all, start: 4, duration: 1.2, parameters: {stddev_per_m2: 0.01}}",
                            "{type: sunlight_holes, target: front, start: 4, duration: 1.2, parameters: {patches: 20, radius_px: 8}}",
                            "{type: motion_blur, target: all, start: 4, duration: 1.2, parameters: {length_px: 7, angle_deg: 30}}"})
    expectDepthDegraded(courseWithFaults("stairs_10", std::string("[") + fault + "]"), 4 * kSecond, 5500 * kMillisecond,
                        std::string("stairs_10 with ") + fault);
}
