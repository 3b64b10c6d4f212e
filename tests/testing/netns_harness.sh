# Shared by the scripts that run ponder in network namespaces (sourced, not
# run). The caller sets `work` (a scratch folder for logs) before sourcing.
#
#   netns_add NAME      create a namespace with loopback up; removed on exit
#   pids+=($!)          background processes killed on exit
#   fail MESSAGE        print FAIL and exit 1
#
# On exit, failed or not, every recorded process is killed and every
# namespace removed; on failure the logs' tails are printed.

pids=()
made=()

cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  for ns in "${made[@]}"; do ip netns delete "$ns" 2>/dev/null || true; done
  for ns in "${made[@]}"; do
    if ip netns list | grep -qw "$ns"; then
      echo "FAIL: could not remove network namespace $ns"
      status=1
    fi
  done
  if ((status != 0)); then
    for log in "$work"/*.log; do
      [[ -f $log ]] && { echo "--- $(basename "$log")"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
  echo "FAIL: $*"
  exit 1
}

netns_add() {
  ip netns add "$1" || fail "cannot create network namespace $1"
  made+=("$1")
  ip -n "$1" link set lo up
}
