#!/usr/bin/env bash
# --calibration DIR, the image model's cameras measuring with a calibration file (ROS
# camera_info YAML) instead of the scenario's lens: viewplan_calibration_check --write keeps
# the lens it estimates from rendered checkerboards as those files, and a run measuring with
# them completes with the rendered run's accuracy; the same files with the wide camera's
# distortion zeroed out (a calibration that ignores the lens) measure worse, so the file is
# what the cameras measure with. Bad files exit 2 naming the file and the key, for
# `viewplan run` and for a camera process alone.
#   calibration_file_test.sh VIEWPLAN CALIBRATION_CHECK CAMERA SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 check_tool=$2 camera=$3 scenario=$4 domain=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check OK WHAT
  if [ "$1" = 0 ]; then echo "ok   $2"; else echo "FAIL $2"; failures=$((failures + 1)); fi
}
run() {  # run OUT ARGS...: a lockstep S3 run of the scenario
  local out=$1; shift
  "$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --record none \
    --no-figures --quiet --out "$out" "$@" >"$out.log" 2>&1
}
mean_head_error() {  # the run's head error, mean over its instants
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "head_error") c = i; next }
           { s += $c; n += 1 } END { printf "%.6f\n", s / n }' "$1/runs/S3-seed1.csv"
}
refused() {  # refused LOG PATTERN...: exit status 2 and every pattern in the log
  local log=$1; shift
  for pattern in "$@"; do grep -q -- "$pattern" "$log" || return 1; done
}

mkdir "$work/estimated"
for cam in wide tele; do
  "$check_tool" --scenario "$scenario" --camera "$cam" --views 20 --write "$work/estimated" \
    >"$work/check-$cam.log" 2>&1
  [ $? -le 1 ] && [ -s "$work/estimated/$cam-left.yaml" ] && [ -s "$work/estimated/$cam-right.yaml" ]
  check $? "the calibration check writes the $cam camera's estimated calibration"
done

run "$work/rendered"
check $? "a run measuring with the scenario's lens completes"
run "$work/estimated-run" --calibration "$work/estimated"
check $? "a run measuring with the estimated calibration completes"
! cmp -s "$work/rendered/runs/S3-seed1.csv" "$work/estimated-run/runs/S3-seed1.csv"
check $? "and its measurements are not the scenario lens's (the estimate is not exact)"

# The wide camera's distortion ignored: its files with zero coefficients.
cp -r "$work/estimated" "$work/undistorted"
for eye in left right; do
  sed -i '/^distortion_coefficients:/,/data:/ s/data: .*/data: [0, 0, 0, 0, 0]/' \
    "$work/undistorted/wide-$eye.yaml"
done
run "$work/undistorted-run" --calibration "$work/undistorted"
check $? "a run measuring with the distortion left out completes"
rendered=$(mean_head_error "$work/rendered")
estimated=$(mean_head_error "$work/estimated-run")
undistorted=$(mean_head_error "$work/undistorted-run")
echo "mean head error [m]: scenario's lens $rendered, estimated $estimated, distortion left out $undistorted"
awk -v r="$rendered" -v e="$estimated" 'BEGIN { exit !(e < 1.5 * r + 0.001) }'
check $? "the estimated calibration measures about as well as the scenario's lens"
awk -v e="$estimated" -v u="$undistorted" 'BEGIN { exit !(u > 2 * e) }'
check $? "leaving the distortion out measures worse: the file is what the camera uses"

# Bad files: every one exits 2 before the run starts, naming the file and the key.
bad() {  # bad NAME SED-EXPRESSION: the estimated files, wide-left.yaml edited
  cp -r "$work/estimated" "$work/$1"
  sed -i "$2" "$work/$1/wide-left.yaml"
}
bad no-matrix '/^camera_matrix:/,+3d'
"$viewplan" run --scenario "$scenario" --calibration "$work/no-matrix" --out "$work/x" >"$work/x.log" 2>&1
[ $? -eq 2 ] && refused "$work/x.log" "--calibration" "no-matrix/wide-left.yaml" "camera_matrix: is missing"
check $? "a file without camera_matrix exits 2 naming the file and the key"
bad fisheye 's/^distortion_model: plumb_bob/distortion_model: equidistant/'
"$viewplan" run --scenario "$scenario" --calibration "$work/fisheye" --out "$work/x" >"$work/x.log" 2>&1
[ $? -eq 2 ] && refused "$work/x.log" "fisheye/wide-left.yaml" "distortion_model" "equidistant"
check $? "another distortion model exits 2 naming the key and the value"
"$viewplan" run --scenario "$scenario" --calibration "$work/none" --out "$work/x" >"$work/x.log" 2>&1
[ $? -eq 2 ] && refused "$work/x.log" "cannot read calibration file $work/none/wide-left.yaml"
check $? "a missing file exits 2 naming it"
"$camera" --name wide --scenario "$scenario" --domain "$domain" --calibration "$work/fisheye" \
  >"$work/x.log" 2>&1
[ $? -eq 2 ] && refused "$work/x.log" "distortion_model"
check $? "a camera process alone exits 2 on it too"
echo "calibration_file: $failures failed"
[ "$failures" -eq 0 ]
