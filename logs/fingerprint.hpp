#pragma once
// The build fingerprint recorded in every log: what must be equal for two runs
// to be promised bit-identical (the platform key: compiler, flags, library
// versions, CPU vector features), plus facts recorded for people (commit, CPU
// model) that do not change the arithmetic.
#include <string>
#include <utility>
#include <vector>

namespace terrace {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

struct Fingerprint {
  KeyValues platform;  // compared for bit-exactness
  KeyValues info;      // recorded only
  KeyValues all() const;
  // Sets a platform entry (replacing one of the same key): facts known only
  // once the run is set up, such as the Mesa that was actually loaded.
  void setPlatform(const std::string& key, const std::string& value);
};

// "mesa" reads "not loaded": a run with cameras sets it to the library it
// rendered with (engine/camera loadedMesaVersion()).
Fingerprint buildFingerprint();
// Who built a run or a result, named in every result line, JUnit file, report
// and summary: the version, the commit (dirty when the tree had uncommitted
// changes) and the fingerprint, the XXH3-64 of the platform key (16 hex digits).
struct BuildIdentity {
  std::string version, commit;  // commit without the "-dirty" suffix
  bool dirty = false;
  std::string fingerprint;
  std::string binary;           // XXH3-64 of the executable itself (this process's build only)
  std::string text() const;     // "0.1.0 abc123…-dirty fingerprint 0123456789abcdef binary …"
};
std::string fingerprintHash(const KeyValues& platform);
// Who made a log, from its fingerprint (no binary: the log cannot say).
BuildIdentity buildIdentity(const Fingerprint& f);
// This process's build: the fingerprint's identity and the executable's hash.
BuildIdentity thisBuild(const Fingerprint& f);

// Keys whose values differ between two platform keys ("key: a != b").
std::vector<std::string> platformDifferences(const KeyValues& a, const KeyValues& b);

}  // namespace terrace
