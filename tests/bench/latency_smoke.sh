#!/usr/bin/env bash
# CI's short run of the latency benchmark (issue 7): it must produce its report, with every
# hop measured and next to its baseline. Speed is not judged here (docs/benchmarks.md).
# Its report stays in REPORT_DIR, so that scripts/test-all.sh can print its deadline-miss
# line into CI's log (a regression is then visible there, though no speed is asserted).
#   latency_smoke.sh VIEWPLAN DOMAIN REPORT_DIR
set -euo pipefail
viewplan=$1 domain=$2 report_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$report_dir"
"$viewplan" bench latency --duration 10 --warmup 1 --baseline-duration 2 --domain "$domain" \
  --out "$work/bench" >"$work/stdout"
cat "$work/stdout"
mkdir -p "$report_dir"
cp "$work/bench/report.md" "$work/bench/hops.csv" "$report_dir/"
python3 - "$work/bench" <<'PY'
import csv, pathlib, sys
out = pathlib.Path(sys.argv[1])
rows = list(csv.DictReader(open(out / "hops.csv")))
names = [r["hop"] for r in rows]
# S3 (the default): one estimate hop per receiver, since its two filters' estimates differ
# in size (docs/benchmarks.md).
expected = ["world → camera (truth)", "camera → estimator (measurement)",
            "estimator → planner-ot (estimate)", "estimator → planner-sl (estimate)",
            "planner → camera (command)", "end to end"]
assert names == expected, f"hops {expected} expected, got {names}"
for r in rows:
    assert int(r["count"]) > 0 and float(r["p50_us"]) > 0, f"nothing measured for {r['hop']}"
for r in rows[:-1]:
    assert int(r["bytes"]) > 0 and float(r["baseline_p50_us"]) > 0, f"no baseline for {r['hop']}"
report = (out / "report.md").read_text()
for needed in ("Deadline misses:", "Compute per instant", "| world |", "| estimator |"):
    assert needed in report, f"report.md lacks '{needed}'"
print(f"report with {len(rows)} rows and CPU use per process")
PY
