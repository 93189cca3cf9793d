#!/usr/bin/env bash
# Falsification against uniform random sampling: runs to the first failing
# case, per problem and search seed (docs/BENCHMARKS.md, docs/FAULTS.md).
#   bash bench/falsify/run.sh [TERRACE] [SEEDS] [RANDOM_CAP]
# For each problem (bench/falsify/*.yaml but requirements.yaml) and search
# seed, over the fault plan's fields (--no-course-variations: the courses'
# variations as the seed draws them): `terrace falsify --algorithm direct --first-failure` (budget 40), then
# `--algorithm random` with the same seed (budget RANDOM_CAP, default 60; a
# search that finds nothing is reported as "> budget"). Lines go to
# bench/falsify/results.tsv (problem, seed, method, runs to the first failure
# or -1, budget, the failing case's reproduce command); a line already there is
# not run again, so the benchmark resumes.
set -u -o pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
T=${1:-$HERE/../../build/release/terrace}
SEEDS=${2:-"1 2 3 4 5"}
CAP=${3:-60}
OUT=$HERE/results.tsv
[ -f "$OUT" ] || printf 'problem\tseed\tmethod\tfirst_failure\tbudget\treproduce\n' >"$OUT"
cd "$HERE/../.." || exit 1
for problem in "$HERE"/*.yaml; do
  name=$(basename "$problem" .yaml)
  [ "$name" = requirements ] && continue
  for seed in $SEEDS; do
    for method in direct random; do
      budget=$([ $method = direct ] && echo 40 || echo "$CAP")
      grep -q "^$name	$seed	$method	" "$OUT" && continue
      json=$("$T" falsify "bench/falsify/$name.yaml" --algorithm $method --search-seed "$seed" --budget "$budget" --first-failure --no-minimize --no-course-variations --json 2>/dev/null | tail -1)
      line=$(python3 -c "
import json, sys
r = json.loads(sys.argv[1])
ff = r['first_failure'] if r['first_failure'] else -1
print('%s\t%s\t%s\t%d\t%s\t%s' % (sys.argv[2], sys.argv[3], sys.argv[4], ff, sys.argv[5], r['reproduce'] if r['fails'] else ''))
" "$json" "$name" "$seed" "$method" "$budget") || { echo "falsify failed: $name seed $seed $method" >&2; continue; }
      echo "$line" | tee -a "$OUT" | cut -f1-5
    done
  done
done
python3 - "$OUT" <<'PY'
import sys, statistics
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])][1:]
for p in sorted({r[0] for r in rows}):
    for m in ('direct', 'random'):
        v = [(int(r[3]), int(r[4])) for r in rows if r[0] == p and r[2] == m]
        text = ' '.join(str(f) if f > 0 else '>%d' % b for f, b in v)
        print('%-16s %-7s %s' % (p, m, text))
PY
