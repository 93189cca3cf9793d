#pragma once
// The project's own random streams. The standard library's distributions differ
// between implementations, so sampling code is ours: xoshiro256** for bits,
// 53-bit uniforms, and the Marsaglia polar method for normals.
#include <array>
#include <cstdint>
#include <string_view>

namespace terrace {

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

  // Snapshot state (engine/core/archive.hpp).
  template <class A, class S>
  static void fields(A& a, S& s) {
    a(s.s_, s.has_spare_, s.spare_);
  }
  bool operator==(const Rng& o) const;

 private:
  std::array<std::uint64_t, 4> s_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace terrace
