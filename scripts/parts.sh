# Sourced by scripts/reproduce and scripts/beyond: runs named parts (in the background with `&`
# too) and prints how long each took, so a new study shows what it adds.
#   part NAME CMD...      run CMD, record its wall time under NAME, return CMD's status (in the
#                         background, parts_wait collects it)
#   parts_wait            wait for the background parts; exit 1 if any failed
#   part_total NAME START record the wall time since START (parts_now) under NAME
#   parts_print LABEL     print the table
# The table is kept in FDCMAC_PARTS_LOG, shared with a nested script (reproduce → beyond).

parts_now() { date +%s.%N; }
parts_seconds() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

if [ -z "${FDCMAC_PARTS_LOG:-}" ]; then
  FDCMAC_PARTS_LOG=$(mktemp)
  export FDCMAC_PARTS_LOG
  trap 'rm -f "$FDCMAC_PARTS_LOG"' EXIT
fi

part() {
  local name=$1 start status=0
  shift
  start=$(parts_now)
  "$@" || status=$?
  printf '%s\t%s\n' "$name" "$(parts_seconds "$start")" >>"$FDCMAC_PARTS_LOG"
  return "$status"
}

parts_wait() {
  local failed=0 pid
  for pid in $(jobs -p); do wait "$pid" || failed=1; done
  ((failed == 0)) || { echo "a part failed (see above)" >&2; exit 1; }
}

part_total() { printf '%s\t%s\n' "$1" "$(parts_seconds "$2")" >>"$FDCMAC_PARTS_LOG"; }

parts_print() {
  echo "$1: wall time per part (s; parts side by side overlap)"
  awk -F'\t' '{ printf "  %-28s %7.1f\n", $1, $2 }' "$FDCMAC_PARTS_LOG"
}
