#include "logs/fingerprint.hpp"

#include <google/protobuf/stubs/common.h>
#include <xxhash.h>
#include <zstd.h>

#include <Eigen/Core>
#include <ceres/version.h>
#include <cstdio>
#include <fstream>
#include <map>
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-enum-enum-conversion"  // OpenCV 4.6's headers under C++20
#include <opencv2/core/utility.hpp>
#pragma GCC diagnostic pop
#include <opencv2/core/version.hpp>
#include <sundials/sundials_config.h>

#include "logs/build_info.hpp"
#include "logs/git_commit.hpp"

namespace terrace {
namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      return c == std::string::npos ? line : line.substr(c + 2);
    }
  return "unknown";
}

std::string vectorFeatures() {
  std::string out;
  const auto add = [&](const char* name, bool has) {
    if (!has) return;
    if (!out.empty()) out += ' ';
    out += name;
  };
#if defined(__x86_64__)
  __builtin_cpu_init();
  add("sse4.2", __builtin_cpu_supports("sse4.2"));
  add("avx", __builtin_cpu_supports("avx"));
  add("avx2", __builtin_cpu_supports("avx2"));
  add("fma", __builtin_cpu_supports("fma"));
  add("avx512f", __builtin_cpu_supports("avx512f"));
#else
  out = "non-x86";
#endif
  return out;
}

// What OpenCV's run-time dispatch may use here: the CPU's features less those
// OPENCV_CPU_DISABLE takes away.
std::string opencvDispatch() {
  static const std::pair<int, const char*> features[] = {{CV_CPU_SSE4_1, "sse4.1"}, {CV_CPU_SSE4_2, "sse4.2"}, {CV_CPU_AVX, "avx"},
                                                         {CV_CPU_FMA3, "fma3"},     {CV_CPU_AVX2, "avx2"},     {CV_CPU_AVX_512F, "avx512f"}};
  std::string out;
  for (const auto& [id, name] : features)
    if (cv::checkHardwareSupport(id)) out += (out.empty() ? "" : " ") + std::string(name);
  return out.empty() ? "baseline" : out;
}

}  // namespace

void Fingerprint::setPlatform(const std::string& key, const std::string& value) {
  for (auto& [k, v] : platform)
    if (k == key) {
      v = value;
      return;
    }
  platform.emplace_back(key, value);
}

KeyValues Fingerprint::all() const {
  KeyValues kv = platform;
  kv.insert(kv.end(), info.begin(), info.end());
  return kv;
}

Fingerprint buildFingerprint() {
  Fingerprint f;
  f.platform = {
      {"compiler", TERRACE_COMPILER},
      {"build_type", TERRACE_BUILD_TYPE},
      {"cxx_flags", TERRACE_CXX_FLAGS},
#if defined(__x86_64__)
      {"arch", "x86_64"},
#else
      {"arch", "other"},
#endif
      {"ode", TERRACE_ODE_VERSION},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      {"opencv", CV_VERSION},
      {"ceres", CERES_VERSION_STRING},
      {"sundials", SUNDIALS_VERSION},
      {"mesa", "not loaded"},
      {"protobuf", google::protobuf::internal::VersionString(GOOGLE_PROTOBUF_VERSION)},
      {"yaml-cpp", TERRACE_YAMLCPP_VERSION},
      {"zstd", ZSTD_versionString()},
      {"xxhash", std::to_string(XXH_versionNumber())},
      {"cpu_vector_features", vectorFeatures()},
      {"opencv_dispatch", opencvDispatch()},
  };
#ifdef TERRACE_BUILD_VARIANT
  // A deliberately different build (tests/logs/test_cross_build.cpp).
  f.platform.emplace_back("build_variant", TERRACE_BUILD_VARIANT);
#endif
  f.info = {
      {"terrace_version", TERRACE_VERSION},
      {"git_commit", TERRACE_GIT_COMMIT},
      {"cpu_model", cpuModel()},
  };
  return f;
}

std::string fingerprintHash(const KeyValues& platform) {
  // In key order, so the hash does not depend on the order a log lists them in.
  const std::map<std::string, std::string> sorted(platform.begin(), platform.end());
  std::string text;
  for (const auto& [k, v] : sorted) text += k + '=' + v + '\n';
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
  return buf;
}

BuildIdentity buildIdentity(const Fingerprint& f) {
  BuildIdentity id;
  for (const auto& [k, v] : f.info) {
    if (k == "terrace_version") id.version = v;
    if (k == "git_commit") id.commit = v;
  }
  const std::string suffix = "-dirty";
  if (id.commit.size() > suffix.size() && id.commit.compare(id.commit.size() - suffix.size(), suffix.size(), suffix) == 0) {
    id.dirty = true;
    id.commit.resize(id.commit.size() - suffix.size());
  }
  id.fingerprint = fingerprintHash(f.platform);
  return id;
}

std::string BuildIdentity::text() const {
  return version + " " + commit + (dirty ? "-dirty" : "") + " fingerprint " + fingerprint + (binary.empty() ? "" : " binary " + binary);
}

BuildIdentity thisBuild(const Fingerprint& f) {
  BuildIdentity id = buildIdentity(f);
  // Two binaries of one commit (a rebuild with other flags, a dirty tree) differ here.
  static const std::string exe = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    XXH3_state_t* st = XXH3_createState();
    XXH3_64bits_reset(st);
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) XXH3_64bits_update(st, buf, static_cast<std::size_t>(in.gcount()));
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(st)));
    XXH3_freeState(st);
    return std::string(hex);
  }();
  id.binary = exe;
  return id;
}

std::vector<std::string> platformDifferences(const KeyValues& a, const KeyValues& b) {
  std::map<std::string, std::string> ma(a.begin(), a.end()), mb(b.begin(), b.end());
  std::vector<std::string> out;
  for (const auto& [k, v] : ma) {
    const auto it = mb.find(k);
    if (it == mb.end()) out.push_back(k + ": '" + v + "' != (absent)");
    else if (it->second != v) out.push_back(k + ": '" + v + "' != '" + it->second + "'");
  }
  for (const auto& [k, v] : mb)
    if (!ma.count(k)) out.push_back(k + ": (absent) != '" + v + "'");
  return out;
}

}  // namespace terrace
