#!/usr/bin/env bash
# Determinism rules (docs/ARCHITECTURE.md): nothing in the simulated path reads
# a wall clock or an unseeded random source, uses the standard library's
# distributions, or is built with fast-math / FMA contraction / -march=native.
# The profiler (reporting only) and the CLI are the allowed exceptions. No two
# random draws share one expression (tests/draw_order_scan.py).
set -uo pipefail
src=$1
cd "$src"
fail=0
pattern='system_clock|steady_clock|high_resolution_clock|(^|[^A-Za-z_:.>])time\(|(^|[^A-Za-z_])s?rand\(|random_device|std::(normal|uniform_real|uniform_int|bernoulli)_distribution|std::mt19937|default_random_engine'
hits=$(grep -rnE "$pattern" --include='*.cpp' --include='*.hpp' --include='*.h' \
  engine logs replay fault_injection | grep -v '^engine/core/profiler.hpp:' || true)
if [ -n "$hits" ]; then
  echo "FAIL: wall-clock or unseeded randomness in the simulated path:"; echo "$hits"; fail=1
fi
# The scan itself must be able to fail: it finds a planted use.
probe=$(mktemp -d); trap 'rm -rf "$probe"' EXIT
mkdir -p "$probe/engine"; echo 'auto t = std::chrono::steady_clock::now(); int r = rand();' > "$probe/engine/x.cpp"
(cd "$probe" && grep -rqE "$pattern" engine) || { echo "FAIL: the scan does not detect a planted steady_clock/rand"; fail=1; }
if grep -nE -- '-ffast-math|-march=native|-Ofast' CMakeLists.txt */CMakeLists.txt */*/CMakeLists.txt | grep -v ':[0-9]*: *#'; then
  echo "FAIL: forbidden compiler flag"; fail=1
fi
grep -q -- '-ffp-contract=off' CMakeLists.txt || { echo "FAIL: -ffp-contract=off missing"; fail=1; }
# Two random draws in one expression or argument list (gcc and clang order them
# differently): the product, tests and benches.
if ! python3 tests/draw_order_scan.py engine logs replay fault_injection cli tests bench; then
  echo "FAIL: sequence each draw in its own statement"; fail=1
fi
printf '%s\n' 'void f(Rng& rng) {' '  const Eigen::Vector3d d(rng.normal(0, 1),' '                        rng.normal(0, 1), 0.0);' \
  '  g(sample(rng), sample(rng));' '  double a = rng.normal(); double b = rng.normal();' '  double c = rng.uniform() < 0.5 ? rng.normal() : 0.0; }' > "$probe/engine/draws.cpp"
planted=$(python3 tests/draw_order_scan.py "$probe/engine/draws.cpp" | cut -d: -f2 | tr '\n' ' ')
[ "$planted" = "2 4 " ] || { echo "FAIL: the draw-order scan should find lines 2 and 4 of its probe, found: $planted"; fail=1; }
[ $fail -eq 0 ] && echo "1 passed, 0 failed"
exit $fail
