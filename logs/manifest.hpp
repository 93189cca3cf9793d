#pragma once
// golden/MANIFEST.yaml: one entry per golden log — scenario, seed, hash,
// message count, the platform it was made on, per-channel tolerances for
// comparisons across platforms, and why it last changed.
#include <string>
#include <vector>

#include "logs/compare.hpp"
#include "logs/fingerprint.hpp"

namespace terrace {

struct GoldenEntry {
  std::string scenario;  // path as given to `golden update`, relative to the repository
  std::string log;       // file name, relative to the manifest's folder
  std::uint64_t seed = 0;
  double duration_s = 0.0;  // 0: the scenario's duration; else the golden covers its first duration_s seconds
  std::string hash;
  std::uint64_t messages = 0;
  std::string reason;
  std::string commit;      // the build that made it ("-dirty": from uncommitted sources, see dirty_diff)
  std::string dirty_diff;  // with a dirty commit: XXH3-64 of `git diff HEAD` outside golden/ (golden update --allow-dirty)
  std::vector<std::string> digest_only;  // topic patterns the golden keeps as window digests (a thinned golden)
  KeyValues platform;
  Tolerances tolerances;         // closed-loop logs compared across builds (verify --mode tolerance)
  Tolerances replay_tolerances;  // the stack's outputs when the golden is replayed through another build
};

struct Manifest {
  std::string path;
  std::vector<GoldenEntry> entries;
  GoldenEntry* find(const std::string& log_name);
  const GoldenEntry* find(const std::string& log_name) const;
};

Tolerances defaultTolerances();
Tolerances defaultReplayTolerances();
// A missing file is an empty manifest; a malformed one throws ScenarioError-style messages (file:line: key: what).
Manifest loadManifest(const std::string& path);
// Atomic: temporary file, then rename.
void saveManifest(const Manifest& m);

}  // namespace terrace
