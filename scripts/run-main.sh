#!/usr/bin/env bash
# README command 1: installs what is missing, builds with Cyclone DDS, and runs the main
# job: S1/S2/S3 over 20 seeds each (VIEWPLAN_SEEDS), every run as separate processes over
# DDS (world, 2 cameras, estimator, planners, recorder):
#   paper_dynamic   the object moves; the paper's filter takes it as static
#   paper_static    the object stands still: a landmark to every filter
#   paper_multi_object  two moving people: S1, S2, S3 and S4 (the camera assignment)
#   the robustness sweep: the paper's dynamic world with the filters' random walk at
#                   0, 0.001, 0.003, 0.01 (matched to the true motion), 0.03 m per instant,
#                   and the constant-velocity model beside it (DESIGN.md §7: the headline)
# Results: results/<scenario>-compare/ and results/paper_dynamic-sweep/ (summary.json,
# report.md, figures/, runs/), and results/report.md: the finding and every table.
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
echo
echo "== paper_multi_object: S1, S2, S3, S4 over $seeds seeds, each run as separate processes over DDS"
"$viewplan" compare --scenario scenarios/paper_multi_object.yaml --strategies S1 S2 S3 S4 \
  --seeds "$seeds" --jobs 2 --out results/paper_multi_object-compare
echo
echo "== robustness to the filters' object model: paper_dynamic, random walk swept"
"$viewplan" sweep --scenario scenarios/paper_dynamic.yaml \
  --set filter.random_walk_sigma=0,0.001,0.003,0.01,0.03 \
  --also constant_velocity=scenarios/dynamic_constant_velocity.yaml \
  --seeds "$seeds" --jobs 2 --out results/paper_dynamic-sweep
echo
/usr/bin/python3 tools/report/main_report.py results
