# Stage timer of the test scripts (sourced): `stage NAME CMD...` runs CMD, prints
# "stage: NAME N s" on stderr and, when ROCKET_STAGE_LOG names a file, appends "NAME N START" to it
# (START in epoch seconds); `stage_summary` prints every logged stage and the wall time from the first
# start to the last end as one line (.ci/run ends with it). Stages may overlap (the target tests run side
# by side), so the wall time is less than the sum.
stage() {
  local name=$1 start rc=0
  shift
  start=$(date +%s)
  "$@" || rc=$?
  local secs=$(( $(date +%s) - start ))
  echo "stage: $name $secs s$([ $rc -ne 0 ] && echo " (exit $rc)")" >&2
  if [ -n "${ROCKET_STAGE_LOG:-}" ]; then echo "$name $secs $start" >> "$ROCKET_STAGE_LOG"; fi
  return $rc
}

stage_summary() {
  [ -n "${ROCKET_STAGE_LOG:-}" ] && [ -s "$ROCKET_STAGE_LOG" ] || return 0
  awk '{ line = line sep $1 " " $2 " s"; sep = ", "
         if (first == "" || $3 < first) first = $3
         if ($3 + $2 > last) last = $3 + $2 }
       END { print "ci-stages: " line "; wall " last - first " s" }' "$ROCKET_STAGE_LOG"
}
