#!/usr/bin/env bash
# Runs every fuzz target for a set time (make fuzz):
#   scripts/fuzz.sh BUILD_FUZZ AVATARA_BINARY SECONDS [TARGET...]
# Each target starts from its seeds (fuzz/seeds.sh) and the corpus it grew before (kept in
# BUILD_FUZZ/corpus); FUZZ_JOBS run at a time (default 2). A crash is copied to tests/corpus/<target>/, which
# `make test` replays; the run then fails. Per target it prints executions and coverage.
set -euo pipefail
build=$1
avatara=$2
seconds=$3
shift 3
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(bvh face script control_protocol description motion_database eaf)
root=$(cd "$(dirname "$0")/.." && pwd)
work="$build/fuzz-run"
rm -rf "$work/crashes"  # this run's findings only; earlier ones are kept in tests/corpus
mkdir -p "$work"
"$root/fuzz/seeds.sh" "$work/seeds" "$avatara"

run() {
  local t=$1
  mkdir -p "$build/corpus/$t" "$work/crashes/$t"
  "$build/fuzz/fuzz_$t" "$build/corpus/$t" "$work/seeds/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 \
    -artifact_prefix="$work/crashes/$t/" -print_final_stats=1 >"$work/$t.log" 2>&1 || true
}

export -f run
export build work seconds
printf "%s\n" "${targets[@]}" | xargs -P "${FUZZ_JOBS:-2}" -I{} bash -c "run {}"

failed=0
printf '%-18s %12s %10s %8s %8s\n' target executions exec/s coverage crashes
for t in "${targets[@]}"; do
  log="$work/$t.log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  crashes=0
  for f in "$work/crashes/$t"/*; do
    [[ -e "$f" ]] || continue
    crashes=$((crashes + 1))
    mkdir -p "$root/tests/corpus/$t"
    cp "$f" "$root/tests/corpus/$t/$(basename "$f")"
  done
  printf '%-18s %12s %10s %8s %8s\n' "$t" "$runs" "$speed" "$cov" "$crashes"
  if [[ $crashes -gt 0 ]]; then
    failed=1
    echo "  $t: see $log; the inputs are in tests/corpus/$t/" >&2
  fi
done
exit $failed
