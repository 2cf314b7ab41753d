# Sourced by the tests that start a run's services themselves (and supervise them with
# `viewplan run --external-services`): the list is the services' own (`viewplan services`),
# never written out by hand.
#
# run_services VIEWPLAN SCENARIO STRATEGY OUT_DIR CALLBACK: for each service of the run, in
# the order `viewplan run` starts them, calls
#   CALLBACK FILE_NAME EXECUTABLE ARGUMENTS...
# with FILE_NAME the service's name with / as - (camera-wide), EXECUTABLE the one beside
# VIEWPLAN, and the recorder's ARGUMENTS ending in --out OUT_DIR. In this shell, so that
# the callback may start processes and keep their pids. Returns 1 if the list is empty.
run_services() {
  local viewplan=$1 scenario=$2 strategy=$3 out_dir=$4 callback=$5
  local listed name executable arguments count=0
  listed=$("$viewplan" services --scenario "$scenario" --strategy "$strategy") || return 1
  while read -r name executable arguments; do
    [ -n "$name" ] || continue
    local out=()
    [ "$name" = recorder ] && out=(--out "$out_dir")
    # shellcheck disable=SC2086  # the arguments are words without spaces
    "$callback" "${name//\//-}" "$(dirname "$viewplan")/$executable" $arguments "${out[@]}"
    count=$((count + 1))
  done <<<"$listed"
  [ "$count" -gt 0 ]
}
