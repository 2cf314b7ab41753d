#!/usr/bin/env bash
# README command 1: installs what is missing, builds with Cyclone DDS, and runs the main
# job: the paper's dynamic and static scenarios, S1/S2/S3 over 20 seeds each, every run
# as separate processes over DDS (world, 2 cameras, estimator, planners, recorder).
# Results: results/paper_dynamic-compare/ and results/paper_static-compare/ (summary.json,
# report.md, figures/, runs/).
#
# With arguments, they go to `viewplan` instead, e.g.
#   bash scripts/run-main.sh run --strategy S1 --seed 3
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
bash scripts/install-deps.sh
bash scripts/build.sh cyclonedds build/cyclonedds
viewplan=./build/cyclonedds/bin/viewplan
if [ "$#" -gt 0 ]; then
  exec "$viewplan" "$@"
fi
seeds=${VIEWPLAN_SEEDS:-20}
for scenario in paper_dynamic paper_static; do
  echo
  echo "== $scenario: S1, S2, S3 over $seeds seeds, each run as separate processes over DDS"
  "$viewplan" compare --scenario "scenarios/$scenario.yaml" --seeds "$seeds" --jobs 2 \
    --out "results/$scenario-compare"
done
