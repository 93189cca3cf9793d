#pragma once
// The project's own random streams. The standard library's distributions differ
// between implementations, so sampling code is ours: xoshiro256** for bits,
// 53-bit uniforms, and the Marsaglia polar method for normals.
#include <cstdint>
#include <string_view>

namespace terrace {

class ArchiveWriter;
class ArchiveReader;

// A seed for one named stream of a run, so components never share a stream
// and adding a component does not shift the numbers another one sees.
std::uint64_t deriveSeed(std::uint64_t run_seed, std::string_view stream_name);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  std::uint64_t nextU64();
  double uniform();                       // [0, 1)
  double uniform(double lo, double hi);   // [lo, hi)
  double normal();                        // N(0, 1)
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);
  bool operator==(const Rng& o) const;

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace terrace
