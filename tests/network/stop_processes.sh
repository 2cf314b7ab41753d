# stop_processes PID...: SIGTERM, up to 5 s for them to exit, then SIGKILL for any left.
# Sourced by the tests that run services in network namespaces: they call it before they
# delete the namespaces. A Cyclone DDS participant that is being deleted wakes its receive
# threads with a packet to its own sockets; once its namespace's link is gone that packet
# never comes and the process hangs in dds_delete for ever (one was found orphaned, an
# estimator of a finished network test, after the test had passed).
stop_processes() {
  [ $# -gt 0 ] || return 0
  kill "$@" 2>/dev/null
  local _ pid alive
  for _ in $(seq 50); do
    alive=0
    for pid in "$@"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && return 0
    sleep 0.1
  done
  kill -KILL "$@" 2>/dev/null
  wait "$@" 2>/dev/null
  return 0
}
