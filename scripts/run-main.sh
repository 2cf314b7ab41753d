#!/usr/bin/env bash
# README command 1: installs what is missing, builds with Cyclone DDS, and runs the main
# job: the paper's scenarios, S1/S2/S3 over 20 seeds each (VIEWPLAN_SEEDS), every run as
# separate processes over DDS (world, 2 cameras, estimator, planners, recorder):
#   paper_dynamic                    the object moves; the filters' random walk matches it
#   paper_dynamic_unmodelled_motion  the same world, filters that take the object as
#                                    static: where the paper's gap appears (docs/results.md)
#   paper_static                     the object stands still
# Results: results/<scenario>-compare/ (summary.json, report.md, figures/, runs/).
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
for scenario in paper_dynamic paper_dynamic_unmodelled_motion paper_static; do
  echo
  echo "== $scenario: S1, S2, S3 over $seeds seeds, each run as separate processes over DDS"
  "$viewplan" compare --scenario "scenarios/$scenario.yaml" --seeds "$seeds" --jobs 2 \
    --out "results/$scenario-compare"
done
