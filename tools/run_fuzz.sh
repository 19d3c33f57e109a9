#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for SECONDS each (`make fuzz`, FUZZ_SECONDS=60).
#   tools/run_fuzz.sh BUILD_DIR SECONDS [TARGET...]
# Each target starts from tests/fuzz/corpus/<target> (read only) and keeps the inputs it finds in
# BUILD_DIR/fuzz-corpus/<target>; a crash, leak, sanitizer report or hang (> 10 s on one input)
# stops it and leaves the input in BUILD_DIR/fuzz-artifacts/<target>/. Copy such an input into
# tests/fuzz/regressions/<target>/, fix the bug, and ctest replays it from then on.
set -euo pipefail
build=$1
seconds=$2
shift 2
root="$(cd "$(dirname "$0")/.." && pwd)"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_toml tire_toml study_toml footprint_csv record_csv wav)

failed=()
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  artifacts="$build/fuzz-artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  seeds=("$root/tests/fuzz/corpus/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && seeds+=("$root/tests/fuzz/regressions/$t")
  echo "tpn fuzz: $t for ${seconds} s (corpus $corpus)"
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "${seeds[@]}" \
      >"$build/fuzz-$t.log" 2>&1; then
    failed+=("$t")
    echo "tpn fuzz: $t FAILED: see $build/fuzz-$t.log and $artifacts/" >&2
    tail -n 30 "$build/fuzz-$t.log" >&2
  else
    grep -E '^stat::number_of_executed_units|^stat::new_units_added' "$build/fuzz-$t.log" |
      sed "s/^/  /"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "tpn fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
echo "tpn fuzz: ${#targets[@]} targets, ${seconds} s each, nothing found"
