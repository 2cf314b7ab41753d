#!/usr/bin/env bash
# Whether two builds give the same runs, byte for byte: the per-run CSVs of every
# scenarios/paper_*.yaml with S1, S2 and S3 for seeds 1-5, in process (lockstep), from
# each build's `viewplan run`. A refactoring must leave them identical (issue 18); a change
# to the numerics is reported by how far apart they are.
#
#   tools/check/same_run_csvs.sh OLD_BIN_DIR NEW_BIN_DIR [WORK_DIR]
#
# e.g. with a worktree of the commit before: git worktree add /tmp/old HEAD~1 &&
# cmake -S /tmp/old -B /tmp/old/build -G Ninja && cmake --build /tmp/old/build --target viewplan
# then tools/check/same_run_csvs.sh /tmp/old/build/bin build/cyclonedds/bin
# Exit 0 if all are identical, 1 if any differs (with the largest relative difference and
# the columns that differ: a change to the planner's search alone changes planner_updates,
# the count of its covariance updates, and nothing else).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: tools/check/same_run_csvs.sh OLD_BIN_DIR NEW_BIN_DIR [WORK_DIR]" >&2; exit 2; }
old=$1 new=$2 work=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/../.." && pwd)
for side in old new; do
  bin=${!side}
  [ -x "$bin/viewplan" ] || { echo "same_run_csvs.sh: $bin/viewplan is not an executable" >&2; exit 2; }
  mkdir -p "$work/$side"
  for scenario in "$root"/scenarios/paper_*.yaml; do
    name=$(basename "$scenario" .yaml)
    for strategy in S1 S2 S3; do
      for seed in 1 2 3 4 5; do
        "$bin/viewplan" run --transport inproc --scenario "$scenario" --strategy $strategy \
          --seed $seed --out "$work/$side/run" --no-figures --quiet --no-report >/dev/null
        for csv in "$work/$side/run/runs/"*.csv; do cp "$csv" "$work/$side/$name-$(basename "$csv")"; done
        rm -rf "$work/$side/run"
      done
    done
  done
done
count=$(ls "$work/old" | wc -l)
if diff -rq "$work/old" "$work/new" >/dev/null; then
  echo "same_run_csvs.sh: all $count CSVs identical ($work)"
  exit 0
fi
python3 - "$work/old" "$work/new" <<'PY'
import csv, os, sys
old, new = sys.argv[1], sys.argv[2]
worst, where, differing, columns = 0.0, "", 0, set()
for name in sorted(os.listdir(old)):
    a = list(csv.reader(open(os.path.join(old, name))))
    b = list(csv.reader(open(os.path.join(new, name))))
    if a == b:
        continue
    differing += 1
    if len(a) != len(b):
        print(f"{name}: {len(a)} rows against {len(b)}"); continue
    for row_a, row_b in zip(a[1:], b[1:]):
        for column, x, y in zip(a[0], row_a, row_b):
            if x == y:
                continue
            columns.add(column)
            try:
                rel = abs(float(x) - float(y)) / max(abs(float(x)), abs(float(y)), 1e-300)
            except ValueError:
                rel = float("inf")
            if rel > worst:
                worst, where = rel, f"{name}, column {column}: {x} against {y}"
print(f"same_run_csvs.sh: {differing} of {len(os.listdir(old))} CSVs differ; "
      f"largest relative difference {worst:.3g} ({where}); columns that differ: "
      f"{', '.join(sorted(columns))}")
PY
exit 1
