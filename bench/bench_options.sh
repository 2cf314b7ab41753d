# The options bench/scaling.sh and bench/locality.sh share, parsed once (sourced by both):
#   bench_options SCRIPT DEFAULT_TIMEOUT DEFAULT_PARTS "$@"
# takes BUILD_DIR OUT.csv [--timeout S] [--cpu N] [--parts "p1 p2"] and sets build, out,
# timeout_s, cpu and parts; exits 2 with the usage on anything else.
bench_options() {
  local script=$1
  timeout_s=$2 parts=$3 cpu=1
  shift 3
  local usage="usage: $script BUILD_DIR OUT.csv [--timeout S] [--cpu N] [--parts \"p1 p2\"]"
  [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
  build=$1 out=$2
  shift 2
  while [ $# -gt 0 ]; do
    case $1 in
      --timeout) timeout_s=$2; shift 2 ;;
      --cpu) cpu=$2; shift 2 ;;
      --parts) parts=$2; shift 2 ;;
      *) echo "$script: unknown option $1" >&2; echo "$usage" >&2; exit 2 ;;
    esac
  done
}
